#pragma once
// PointSetReader: n-D points from a text or CSV file, one point a line, coordinates separated by
// commas, semicolons and/or whitespace. '#' starts a comment. The first line is a header, and is
// skipped, only when none of its fields reads as a number ("x0,x1,label"; "inf,0,0" is a point,
// and an error). Every point must have the same number of finite coordinates. The number of
// points is checked against the scene limits (geometry/mesh_file_limits.h) before the points are
// allocated.

#include <ndrender/core/error.h>

#include <Eigen/Dense>
#include <filesystem>
#include <string>

namespace ndr {

// n×N: one column a point. Throws InputError("file:line:col: …") for a malformed or empty file.
Eigen::MatrixXd parse_point_set(const std::string& text, const std::string& file);
Eigen::MatrixXd read_point_set(const std::filesystem::path& path, const SourceLocation& where = {});

}  // namespace ndr
