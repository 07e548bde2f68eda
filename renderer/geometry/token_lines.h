#pragma once
// TokenLines: a line-oriented text format split into tokens with their positions, for the OFF
// and point-set readers. '#' starts a comment to the end of the line; lines with no tokens are
// dropped; tokens are separated by whitespace and by any of the extra separator characters.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ndr {

struct Token {
  std::string_view text;
  int column = 1;  // 1-based
};

struct TokenLine {
  int line = 1;  // 1-based
  std::vector<Token> tokens;
};

// The views point into `text`, which must outlive the result.
std::vector<TokenLine> split_token_lines(std::string_view text,
                                         std::string_view extra_separators = {});

// The whole token as a finite double, or nothing.
std::optional<double> parse_finite_double(std::string_view token);
// The whole token as a non-negative integer that fits in 64 bits, or nothing.
std::optional<unsigned long long> parse_count(std::string_view token);

}  // namespace ndr
