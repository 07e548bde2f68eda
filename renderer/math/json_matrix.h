#pragma once
// Vectors [x, …] and matrices [[…], …] (row by row) of numbers in JSON inputs (Gaussian files,
// rotation keys), read through the JSON reader (core/json_reader.h), so that an error points at
// the number or row that is wrong.

#include <ndrender/core/json_reader.h>

#include <Eigen/Dense>
#include <string>

namespace ndr {

// `expected` says what the value is for in messages, e.g. "a mean [x, y, …]".
Eigen::VectorXd json_vector(const JsonValue& v, const std::string& expected);
// At least one row, every row as long as the first.
Eigen::MatrixXd json_matrix(const JsonValue& v, const std::string& expected);

}  // namespace ndr
