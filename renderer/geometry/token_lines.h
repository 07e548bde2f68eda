#pragma once
// TokenLineReader: a line-oriented text format read as tokens with their positions, one line at a
// time, for the OFF and point-set readers. '#' starts a comment to the end of the line; lines with
// no tokens are skipped; tokens are separated by whitespace and by any of the extra separator
// characters. Columns count UTF-8 code points, as editors do (core/input_file.h's text_position).
//
// Reading one line at a time keeps the memory of a reader at the size of the file plus what it
// builds, and lets it compare a count declared in the file with the bytes that are left.
//
// Speed (a million-row CSV is read in one pass a row): separators are looked up in a 256-entry
// table, a row of ASCII bytes only takes its columns from the byte offsets (one column a byte),
// and only a row with other bytes counts code points byte by byte.

#include <array>
#include <cstddef>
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

  // The column of tokens[index], or the column just after the last token when index is past it.
  int column_of(std::size_t index) const;
};

class TokenLineReader {
 public:
  // The views point into `text`, which must outlive the reader.
  explicit TokenLineReader(std::string_view text, std::string_view extra_separators = {});

  // The next line that has tokens, or nullptr at the end of the text. The line stays valid until
  // the next call.
  const TokenLine* next();
  // The bytes after the line last returned (after its newline).
  std::size_t bytes_left() const { return text_.size() - offset_; }

 private:
  bool is_separator(char c) const { return separator_[static_cast<unsigned char>(c)]; }
  // The row's tokens up to its end or its first '#'.
  void split(std::string_view row, int line);

  std::string_view text_;
  std::array<bool, 256> separator_{};  // whitespace, the extra separators (not '#', not '\n')
  std::size_t offset_ = 0;
  int line_ = 1;
  TokenLine current_;
};

// The number of lines with tokens in `text`.
std::size_t count_token_lines(std::string_view text, std::string_view extra_separators = {});

// The whole token as a finite double, or nothing.
std::optional<double> parse_finite_double(std::string_view token);
// Whether the whole token reads as a number at all, finite or not ("1", "-2e5", "inf", "nan",
// "1e999"): a row of such tokens is data, never a header.
bool reads_as_number(std::string_view token);

// The separators of point files besides whitespace (CSV and semicolon-separated files).
inline constexpr std::string_view kPointFileSeparators = ",;";

// A header row names columns ("x0,x1,label"): none of its fields reads as a number. A row with any
// number in it ("inf,0,0", "1,2,x") is data, and its bad fields are errors.
bool is_header_row(const TokenLine& row);
// The whole token as a non-negative integer that fits in 64 bits, or nothing.
std::optional<unsigned long long> parse_count(std::string_view token);

}  // namespace ndr
