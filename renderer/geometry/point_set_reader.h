#pragma once
// PointSetReader: n-D points from a text or CSV file, one point a line, coordinates separated by
// commas and/or whitespace. '#' starts a comment. A first line that is not all numbers is a
// header and is skipped. Every point must have the same number of coordinates.

#include <Eigen/Dense>
#include <filesystem>
#include <string>

#include "core/error.h"

namespace ndr {

// n×N: one column a point. Throws InputError("file:line:col: …") for a malformed or empty file.
Eigen::MatrixXd parse_point_set(const std::string& text, const std::string& file);
Eigen::MatrixXd read_point_set(const std::filesystem::path& path, const SourceLocation& where = {});

}  // namespace ndr
