#include <ndrender/core/error.h>
#include <ndrender/geometry/off_color.h>

#include <cmath>

namespace ndr {

OffColor parse_off_color(const TokenLine& row, std::size_t first, std::size_t count,
                         const std::string& file) {
  NDR_DCHECK(count == 3 || count == 4);
  NDR_DCHECK(first + count <= row.tokens.size());
  const auto fail = [&](std::size_t token, const std::string& message) {
    throw InputError(SourceLocation{file, row.line, row.column_of(token), {}}, message);
  };
  const std::string expected = "expected a colour component 0 … 1, or an integer 0 … 255";
  double value[4] = {0, 0, 0, 0};
  std::size_t above_one = count;  // the first component > 1, if any
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t token = first + k;
    const std::string text = printable(row.tokens[token].text);
    const auto x = parse_finite_double(row.tokens[token].text);
    if (!x) fail(token, "'" + text + "' is not a finite number; " + expected);
    if (*x < 0) fail(token, "the colour component '" + text + "' is negative; " + expected);
    if (*x > 255) fail(token, "the colour component '" + text + "' is above 255; " + expected);
    if (*x > 1 && above_one == count) above_one = k;
    value[k] = *x;
  }
  double scale = 1;
  if (above_one < count) {  // Geomview's integers 0 … 255
    scale = 255;
    for (std::size_t k = 0; k < count; ++k)
      if (value[k] != std::floor(value[k]))
        fail(first + k, "the colour component '" + printable(row.tokens[first + k].text) +
                            "' is not a whole number, but the colour's component '" +
                            printable(row.tokens[first + above_one].text) +
                            "' is above 1, so the colour is on the 0 … 255 scale; expected "
                            "integers 0 … 255, or every component 0 … 1");
  }
  return {value[0] / scale, value[1] / scale, value[2] / scale};
}

}  // namespace ndr
