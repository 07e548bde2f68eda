#include <ndrender/geometry/token_lines.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace ndr {

int TokenLine::column_of(std::size_t index) const {
  if (index < tokens.size()) return tokens[index].column;
  if (tokens.empty()) return 1;
  const Token& last = tokens.back();
  int width = 0;
  for (const char c : last.text) width += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return last.column + width;
}

namespace {

std::array<bool, 256> separator_table(std::string_view extra_separators) {
  std::array<bool, 256> table{};
  for (const char c : std::string_view(" \t\r\v\f")) table[static_cast<unsigned char>(c)] = true;
  for (const char c : extra_separators) table[static_cast<unsigned char>(c)] = true;
  return table;
}

// Whether every byte of `row` is ASCII (then a column is a byte).
bool all_ascii(std::string_view row) {
  unsigned char any = 0;
  for (const char c : row) any |= static_cast<unsigned char>(c);
  return any < 0x80;
}

}  // namespace

TokenLineReader::TokenLineReader(std::string_view text, std::string_view extra_separators)
    : text_(text), separator_(separator_table(extra_separators)) {}

void TokenLineReader::split(std::string_view row, int line) {
  current_.line = line;
  current_.tokens.clear();
  row = row.substr(0, row.find('#'));
  const std::size_t n = row.size();
  if (all_ascii(row)) {
    std::size_t k = 0;
    while (k < n) {
      while (k < n && is_separator(row[k])) ++k;
      const std::size_t start = k;
      while (k < n && !is_separator(row[k])) ++k;
      if (k > start)
        current_.tokens.push_back({row.substr(start, k - start), static_cast<int>(start) + 1});
    }
    return;
  }
  int column = 1;
  std::size_t k = 0;
  const auto advance = [&] {
    // A UTF-8 continuation byte does not start a new column.
    column += (static_cast<unsigned char>(row[k]) & 0xC0) != 0x80;
    ++k;
  };
  while (k < n) {
    while (k < n && is_separator(row[k])) advance();
    const std::size_t start = k;
    const int start_column = column;
    while (k < n && !is_separator(row[k])) advance();
    if (k > start) current_.tokens.push_back({row.substr(start, k - start), start_column});
  }
}

const TokenLine* TokenLineReader::next() {
  while (offset_ < text_.size()) {
    const std::size_t newline = text_.find('\n', offset_);
    const std::size_t end = std::min(newline, text_.size());
    const std::string_view row = text_.substr(offset_, end - offset_);
    offset_ = newline == std::string_view::npos ? text_.size() : newline + 1;
    split(row, line_++);
    if (!current_.tokens.empty()) return &current_;
  }
  return nullptr;
}

std::size_t count_token_lines(std::string_view text, std::string_view extra_separators) {
  // A line has tokens when a byte before its end and its first '#' is not a separator.
  const std::array<bool, 256> separator = separator_table(extra_separators);
  std::size_t count = 0;
  std::size_t k = 0;
  const std::size_t n = text.size();
  while (k < n) {
    while (k < n && separator[static_cast<unsigned char>(text[k])]) ++k;
    if (k == n) break;
    if (text[k] != '\n' && text[k] != '#') ++count;
    const std::size_t newline = text.find('\n', k);
    if (newline == std::string_view::npos) break;
    k = newline + 1;
  }
  return count;
}

namespace {

// from_chars reads no leading '+', which the formats allow ("+-1" stays wrong).
std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  return token;
}

}  // namespace

std::optional<double> parse_finite_double(std::string_view token) {
  token = without_plus(token);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

bool reads_as_number(std::string_view token) {
  token = without_plus(token);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return !token.empty() && ptr == token.data() + token.size() &&
         (ec == std::errc() || ec == std::errc::result_out_of_range);
}

std::optional<unsigned long long> parse_count(std::string_view token) {
  unsigned long long value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || ptr != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

bool is_header_row(const TokenLine& row) {
  return std::none_of(row.tokens.begin(), row.tokens.end(),
                      [](const Token& t) { return reads_as_number(t.text); });
}

}  // namespace ndr
