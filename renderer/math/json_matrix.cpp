#include <ndrender/math/json_matrix.h>

namespace ndr {

Eigen::VectorXd json_vector(const JsonValue& v, const std::string& expected) {
  const std::size_t n = v.as_array(expected);
  Eigen::VectorXd out(static_cast<Eigen::Index>(n));
  const std::string element = "a number (in " + expected + ")";
  for (std::size_t i = 0; i < n; ++i) out(static_cast<Eigen::Index>(i)) = v[i].as_number(element);
  return out;
}

Eigen::MatrixXd json_matrix(const JsonValue& v, const std::string& expected) {
  const std::size_t rows = v.as_array(expected);
  if (rows == 0 || !v[0].is_array()) v.wrong_type(expected);
  const std::size_t columns = v[0].size();
  const std::string row_expected = "a row of numbers (in " + expected + ")";
  // No matrix has rows of no numbers (and Eigen's row blocks of a 0-column matrix would offset a
  // null pointer: found by the rotation-keys fuzzer).
  if (columns == 0) v[0].fail(v[0].name() + " is empty; expected " + row_expected);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(columns));
  for (std::size_t r = 0; r < rows; ++r) {
    const JsonValue row = v[r];
    if (row.as_array(row_expected) != columns)
      row.fail(row.name() + " has " + std::to_string(row.size()) + " numbers; expected " +
               std::to_string(columns) + ", as many as the first row (in " + expected + ")");
    m.row(static_cast<Eigen::Index>(r)) = json_vector(row, row_expected).transpose();
  }
  return m;
}

}  // namespace ndr
