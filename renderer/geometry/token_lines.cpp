#include "geometry/token_lines.h"

#include <charconv>
#include <cmath>

namespace ndr {

std::vector<TokenLine> split_token_lines(std::string_view text, std::string_view extra_separators) {
  std::vector<TokenLine> lines;
  int line = 1;
  std::size_t i = 0;
  while (i <= text.size()) {
    const std::size_t end = std::min(text.find('\n', i), text.size());
    std::string_view row = text.substr(i, end - i);
    if (const std::size_t hash = row.find('#'); hash != std::string_view::npos)
      row = row.substr(0, hash);
    TokenLine tl{line, {}};
    std::size_t k = 0;
    const auto is_sep = [&](char c) {
      return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' ||
             extra_separators.find(c) != std::string_view::npos;
    };
    while (k < row.size()) {
      while (k < row.size() && is_sep(row[k])) ++k;
      const std::size_t start = k;
      while (k < row.size() && !is_sep(row[k])) ++k;
      if (k > start)
        tl.tokens.push_back({row.substr(start, k - start), static_cast<int>(start) + 1});
    }
    if (!tl.tokens.empty()) lines.push_back(std::move(tl));
    ++line;
    i = end + 1;
  }
  return lines;
}

std::optional<double> parse_finite_double(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);  // from_chars rejects '+'
  double value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::optional<unsigned long long> parse_count(std::string_view token) {
  unsigned long long value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || ptr != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

}  // namespace ndr
