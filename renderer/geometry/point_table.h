#pragma once
// PointTable: a point set given in memory (Python's Scene.from_dict with numpy arrays) instead of
// a point file: the coordinates, and named data columns for color_by and size_by.
//
// take_point_columns() gives the builder what parse_point_columns (point_columns_reader.h)
// gives it for a file with a header, by the same rules: color_by names a column of numbers or of
// text (categories, numbered in order of first appearance, at most PointColumns::kMaxCategories;
// numbers are categories too when the request says so, named by their shortest round-trip text);
// size_by a column of numbers; every number finite. The coordinates are the table's own (the
// "columns" key is for files). Errors name the column and the row, at `where` (the shape's key).

#include <ndrender/core/error.h>
#include <ndrender/geometry/point_columns_reader.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ndr {

struct PointTableColumn {
  std::string name;
  std::vector<double> numbers;     // a column of numbers, or
  std::vector<std::string> texts;  // a column of text (one of the two has a value a point)
};

struct PointTable {
  Eigen::MatrixXd points;  // dim × count, one column a point
  std::vector<PointTableColumn> columns;
};

// Moves table.points into the result (the table is used once). Throws InputError at `where`
// (points: where.json_path + "/points", data: "/data/<name>").
PointColumns take_point_columns(PointTable& table, const PointColumnsRequest& request,
                                const SourceLocation& where);

}  // namespace ndr
