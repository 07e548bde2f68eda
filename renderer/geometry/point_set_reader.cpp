#include "geometry/point_set_reader.h"

#include <vector>

#include "core/input_file.h"
#include "geometry/token_lines.h"

namespace ndr {

namespace {
// Above this many coordinates (2 GiB of doubles) a point file is beyond what the renderer accepts.
constexpr std::size_t kMaxPointCoordinates = std::size_t{1} << 28;
}  // namespace

Eigen::MatrixXd parse_point_set(const std::string& text, const std::string& file) {
  std::vector<TokenLine> lines = split_token_lines(text, ",;");
  std::size_t first = 0;
  const auto numeric = [](const TokenLine& row) {
    for (const Token& t : row.tokens)
      if (!parse_finite_double(t.text)) return false;
    return true;
  };
  if (!lines.empty() && !numeric(lines[0])) first = 1;  // a header row such as "x,y,z,w"
  if (first >= lines.size())
    throw InputError(
        SourceLocation{file, 1, 1, {}},
        "the point file has no points; expected one point a line, e.g. '0.5, 1, -2, 0'");
  const std::size_t dim = lines[first].tokens.size();
  const std::size_t count = lines.size() - first;
  if (dim * count > kMaxPointCoordinates)
    throw InputError(SourceLocation{file, 1, 1, {}},
                     "the point file has " + std::to_string(count) + " points; expected at most " +
                         std::to_string(kMaxPointCoordinates / dim));
  Eigen::MatrixXd points(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(count));
  for (std::size_t p = 0; p < count; ++p) {
    const TokenLine& row = lines[first + p];
    if (row.tokens.size() != dim) {
      const std::size_t k = std::min(row.tokens.size(), dim);
      const int column =
          k < row.tokens.size()
              ? row.tokens[k].column
              : row.tokens.back().column + static_cast<int>(row.tokens.back().text.size());
      throw InputError(SourceLocation{file, row.line, column, {}},
                       "this point has " + std::to_string(row.tokens.size()) +
                           " coordinates; expected " + std::to_string(dim) +
                           ", like the first point (line " + std::to_string(lines[first].line) +
                           ")");
    }
    for (std::size_t k = 0; k < dim; ++k) {
      const auto x = parse_finite_double(row.tokens[k].text);
      if (!x)
        throw InputError(SourceLocation{file, row.line, row.tokens[k].column, {}},
                         "'" + std::string(row.tokens[k].text) +
                             "' is not a finite number; expected a coordinate");
      points(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(p)) = *x;
    }
  }
  return points;
}

Eigen::MatrixXd read_point_set(const std::filesystem::path& path, const SourceLocation& where) {
  return parse_point_set(read_input_file(path, "point file", where, kMaxMeshFileBytes),
                         path.string());
}

}  // namespace ndr
