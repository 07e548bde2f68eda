#include <ndrender/cli/number_option.h>
#include <ndrender/core/error.h>
#include <ndrender/core/number_text.h>
#include <ndrender/scene/scene_limits.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

namespace ndr::cli {

namespace {

// A bound as people write it: 0.05, 100, 1e-06.
// The whole text as a T (for a double: NaN and ±inf included), or nothing.
template <class T>
std::optional<T> parse_whole(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars rejects '+'
  T value{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

// "--width is 0", "--at is \"abc\"", "--at is empty": the text as the user gave it.
[[noreturn]] void refuse(std::string_view name, std::string_view text, bool is_number,
                         const std::string& expected) {
  std::string given;
  if (text.empty()) {
    given = "empty";
  } else if (is_number) {
    given = printable(text);
  } else {
    given = "\"" + printable(text) + "\"";
  }
  throw InputError(std::string(name) + " is " + given + "; expected " + expected);
}

bool inside(double v, const RealRange& r) {
  return std::isfinite(v) && (r.min_excluded ? v > r.min : v >= r.min) && v <= r.max;
}

}  // namespace

std::string describe(const IntegerRange& range) {
  if (range.max == INT_MAX) return "an integer ≥ " + std::to_string(range.min);
  return "an integer from " + std::to_string(range.min) + " to " + std::to_string(range.max);
}

std::string describe(const RealRange& range) {
  const bool has_min = std::isfinite(range.min), has_max = std::isfinite(range.max);
  const std::string low = number_text(range.min), high = number_text(range.max);
  if (has_min && has_max)
    return "a finite number in " + std::string(range.min_excluded ? "(" : "[") + low + ", " + high +
           "]";
  if (has_min) return "a finite number " + std::string(range.min_excluded ? "> " : "≥ ") + low;
  if (has_max) return "a finite number ≤ " + high;
  return "a finite number";
}

int parse_integer_option(std::string_view name, std::string_view text, const IntegerRange& range) {
  const std::optional<int> value = parse_whole<int>(text);
  if (!value || *value < range.min || *value > range.max) {
    refuse(name, text, parse_whole<double>(text).has_value(), describe(range));
  }
  return *value;
}

double parse_real_option(std::string_view name, std::string_view text, const RealRange& range) {
  const std::optional<double> value = parse_whole<double>(text);
  if (!value || !inside(*value, range)) refuse(name, text, value.has_value(), describe(range));
  return *value;
}

namespace {

// An option whose text goes to `parse`, and whose result goes to `value`.
template <class T, class Parse>
CLI::Option* add_parsed_option(CLI::App& app, const std::string& name, T& value,
                               const std::string& description, const char* type, Parse parse) {
  CLI::Option* option = app.add_option_function<std::string>(
      name, [&value, parse](const std::string& text) { value = parse(text); }, description);
  return option->type_name(type);
}

}  // namespace

CLI::Option* add_integer_option(CLI::App& app, const std::string& name, int& value,
                                const std::string& description, const IntegerRange& range) {
  return add_parsed_option(app, name, value, description, "INT",
                           [name, range](const std::string& text) {
                             return parse_integer_option(name, text, range);
                           })
      ->default_str(std::to_string(value));
}

CLI::Option* add_real_option(CLI::App& app, const std::string& name, double& value,
                             const std::string& description, const RealRange& range) {
  return add_parsed_option(app, name, value, description, "FLOAT",
                           [name, range](const std::string& text) {
                             return parse_real_option(name, text, range);
                           })
      ->default_str(number_text(value));
}

CLI::Option* add_integer_choice_option(CLI::App& app, const std::string& name, int& value,
                                       const std::string& description,
                                       const std::vector<int>& choices) {
  std::string expected;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) expected += i + 1 == choices.size() ? " or " : ", ";
    expected += std::to_string(choices[i]);
  }
  return add_parsed_option(
             app, name, value, description, "INT",
             [name, choices, expected](const std::string& text) {
               const std::optional<int> v = parse_whole<int>(text);
               if (!v || std::find(choices.begin(), choices.end(), *v) == choices.end())
                 refuse(name, text, parse_whole<double>(text).has_value(), expected);
               return *v;
             })
      ->default_str(std::to_string(value));
}

void add_image_size_options(CLI::App& app, int& width, int& height, const std::string& what) {
  const IntegerRange side{1, kMaxImageSide};
  add_integer_option(app, "--width", width, what + " width", side)->default_str("");
  add_integer_option(app, "--height", height, what + " height", side)->default_str("");
}

}  // namespace ndr::cli
