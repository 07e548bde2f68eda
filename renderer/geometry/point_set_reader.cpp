#include <ndrender/core/input_file.h>
#include <ndrender/geometry/mesh_file_limits.h>
#include <ndrender/geometry/point_set_reader.h>
#include <ndrender/geometry/token_lines.h>

#include <algorithm>

namespace ndr {

namespace {

[[noreturn]] void fail(const std::string& file, const TokenLine& row, std::size_t token,
                       const std::string& message) {
  throw InputError(SourceLocation{file, row.line, row.column_of(token), {}}, message);
}

void read_point(const TokenLine& row, const TokenLine& first, const std::string& file,
                Eigen::Ref<Eigen::VectorXd> point) {
  const auto dim = static_cast<std::size_t>(point.size());
  if (row.tokens.size() != dim)
    fail(file, row, std::min(row.tokens.size(), dim),
         "this point has " + std::to_string(row.tokens.size()) + " coordinates; expected " +
             std::to_string(dim) + ", like the first point (line " + std::to_string(first.line) +
             ")");
  for (std::size_t k = 0; k < dim; ++k) {
    const auto x = parse_finite_double(row.tokens[k].text);
    if (!x)
      fail(file, row, k,
           "'" + printable(row.tokens[k].text) + "' is not a finite number; expected a coordinate");
    point(static_cast<Eigen::Index>(k)) = *x;
  }
}

}  // namespace

Eigen::MatrixXd parse_point_set(const std::string& text, const std::string& file) {
  TokenLineReader lines(text, kPointFileSeparators);
  const TokenLine* row = lines.next();
  if (row && is_header_row(*row)) row = lines.next();
  if (!row)
    throw InputError(
        SourceLocation{file, 1, 1, {}},
        "the point file has no points; expected one point a line, e.g. '0.5, 1, -2, 0'");
  const TokenLine first = *row;
  const std::size_t count =
      1 + count_token_lines(std::string_view(text).substr(text.size() - lines.bytes_left()),
                            kPointFileSeparators);
  check_declared_vertices(count, static_cast<int>(first.tokens.size()), "points",
                          SourceLocation{file, first.line, 1, {}});
  Eigen::MatrixXd points(static_cast<Eigen::Index>(first.tokens.size()),
                         static_cast<Eigen::Index>(count));
  read_point(first, first, file, points.col(0));
  for (Eigen::Index p = 1; p < points.cols(); ++p)
    read_point(*lines.next(), first, file, points.col(p));
  return points;
}

Eigen::MatrixXd read_point_set(const std::filesystem::path& path, const SourceLocation& where) {
  return parse_point_set(read_input_file(path, "point file", where, kMaxMeshFileBytes),
                         path.string());
}

}  // namespace ndr
