#pragma once
// Numeric command-line options, read by one rule in every subcommand: the option's text is one
// decimal number and nothing else (not empty, no trailing characters, a leading '+' allowed),
// finite (never NaN or ±inf), and inside the option's range. Anything else is an InputError that
// names the option, echoes the text and states the range:
//
//   --width is 0; expected an integer from 1 to 16384
//   --at is "abc"; expected a finite number
//   --fail is nan; expected a finite number ≥ 0
//
// CLI11's own conversion reads "" as 0 and accepts "nan", and its Range/PositiveNumber checks print
// double limits with 309 digits; these options do not use them.

#include <CLI/CLI.hpp>
#include <climits>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace ndr::cli {

// The integers min … max (inclusive). max = INT_MAX reads "≥ min".
struct IntegerRange {
  int min = INT_MIN;
  int max = INT_MAX;
};

inline constexpr IntegerRange kNonNegativeIntegers{0, INT_MAX};

// The finite reals between min and max; min itself is excluded when min_excluded. An infinite
// bound is no bound.
struct RealRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_excluded = false;
};

// "an integer from 1 to 16384", "a finite number in (0, 1]", …: what the messages expect.
std::string describe(const IntegerRange& range);
std::string describe(const RealRange& range);

// The value of option `name` given as `text`; throws InputError as described above.
int parse_integer_option(std::string_view name, std::string_view text, const IntegerRange& range);
double parse_real_option(std::string_view name, std::string_view text, const RealRange& range);

// Adds option `name` (one long name, e.g. "--width") to `app`, read by parse_*_option into `value`
// when given. The help shows the type and the value's current default, as CLI11's would.
CLI::Option* add_integer_option(CLI::App& app, const std::string& name, int& value,
                                const std::string& description, const IntegerRange& range);
CLI::Option* add_real_option(CLI::App& app, const std::string& name, double& value,
                             const std::string& description, const RealRange& range);

// One of a few integers (e.g. --bits 8|16): "--bits is 12; expected 8 or 16".
CLI::Option* add_integer_choice_option(CLI::App& app, const std::string& name, int& value,
                                       const std::string& description,
                                       const std::vector<int>& choices);

// --width and --height, each overriding the scene's image size (0, the default, keeps the
// scene's): 1 … kMaxImageSide pixels, as in a scene file.
void add_image_size_options(CLI::App& app, int& width, int& height,
                            const std::string& what = "Override the scene's image");

}  // namespace ndr::cli
