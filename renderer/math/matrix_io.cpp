// Reading and writing the CLI's matrix text format (see matrix_io.h).
#include <ndrender/core/error.h>
#include <ndrender/core/input_file.h>
#include <ndrender/math/matrix_io.h>

#include <charconv>
#include <vector>

namespace ndr {
namespace {

SourceLocation at(const std::string& file, int line = 0, int column = 0) {
  SourceLocation where;
  where.file = file;
  where.line = line;
  where.column = column;
  return where;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

Eigen::MatrixXd parse_matrix_text(const std::string& text, const std::string& source) {
  // Every number of every row, in reading order; `columns` numbers a row.
  std::vector<double> values;
  values.reserve(text.size() / 8);
  std::size_t rows = 0, columns = 0;
  int first_row_line = 0;
  std::size_t pos = 0;
  int line_number = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + pos, end - pos);
    ++line_number;
    const std::size_t row_start = values.size();
    std::size_t i = 0;
    while (i < line.size() && is_blank(line[i])) ++i;
    const bool comment = i < line.size() && line[i] == '#';
    while (!comment && i < line.size()) {
      std::size_t j = i;
      while (j < line.size() && !is_blank(line[j])) ++j;
      const std::string_view token = line.substr(i, j - i);
      // from_chars rejects a leading '+', which people write; accept it.
      const std::size_t skip = (token.size() > 1 && token[0] == '+') ? 1 : 0;
      double value = 0;
      const auto [ptr, ec] =
          std::from_chars(token.data() + skip, token.data() + token.size(), value);
      if (ec == std::errc::result_out_of_range) {
        throw InputError(
            at(source, line_number, static_cast<int>(i) + 1),
            "the number '" + printable(token) +
                "' is out of the range of a double; expected a magnitude below 1.8e308");
      }
      if (ec != std::errc() || ptr != token.data() + token.size()) {
        throw InputError(at(source, line_number, static_cast<int>(i) + 1),
                         "cannot read '" + printable(token) +
                             "' as a number (expected n lines of n numbers separated by spaces)");
      }
      values.push_back(value);
      i = j;
      while (i < line.size() && is_blank(line[i])) ++i;
    }
    const std::size_t count = values.size() - row_start;
    if (count > 0) {
      if (rows == 0) {
        first_row_line = line_number;
        columns = count;
      } else if (count != columns) {
        throw InputError(at(source, line_number),
                         "this row has " + std::to_string(count) + " numbers but the row on line " +
                             std::to_string(first_row_line) + " has " + std::to_string(columns) +
                             " (the matrix is not square: expected n lines of n numbers)");
      }
      ++rows;
    }
    pos = end + 1;
  }
  if (rows == 0) {
    throw InputError(at(source),
                     "no matrix: the input is empty or only comments (expected n lines of n "
                     "numbers)");
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::MatrixXd m = Eigen::Map<const RowMajor>(
      values.data(), static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(columns));
  return m;
}

Eigen::MatrixXd read_matrix_file(const std::string& path) {
  return parse_matrix_text(read_input_file(path, "matrix file", {}, kMaxMatrixFileBytes), path);
}

std::string format_matrix(const Eigen::MatrixXd& m) {
  // Shortest round trip: std::to_chars without a precision writes the fewest digits that read
  // back as the same double, in the shorter of the fixed and scientific forms (at most 24
  // characters: "-2.2250738585072014e-308").
  std::string out;
  out.reserve(static_cast<std::size_t>(m.size()) * 25 + static_cast<std::size_t>(m.rows()));
  char buf[40];
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      char* p = buf;
      if (j > 0) *p++ = ' ';
      p = std::to_chars(p, buf + sizeof buf, m(i, j)).ptr;
      out.append(buf, static_cast<std::size_t>(p - buf));
    }
    out += '\n';
  }
  return out;
}

}  // namespace ndr
