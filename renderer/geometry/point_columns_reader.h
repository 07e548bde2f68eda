#pragma once
// PointColumnsReader: a point file as a table of named columns, for scenes that choose their
// coordinates and take colours and sizes from data (scene keys "columns", "color_by", "size_by").
//
// The file is the point-set format (point_set_reader.h: one row a line, fields separated by
// commas, semicolons and/or whitespace, '#' comments), with a header row that names the columns
// (a first row none of whose fields reads as a number), each column named once. Each row must have
// as many fields as the header. Only the columns asked for are kept, read in one pass:
//   coordinates  the named columns, in that order; or by default the first `dim` columns whose
//                value in the first row is a number. Every value must be a finite number.
//   color_by     one column: numbers (every value finite), or categories (any text; at most
//                kMaxCategories different values, numbered in order of first appearance), as
//                the scene's colour map needs.
//   size_by      one column of finite numbers.
// Errors name the column and the row (file:line:col: "column \"size\" is 'big' in row 7; expected
// a number …"); a name that is not a column is an error at the scene key that gave it, listing the
// columns. The number of rows is checked against the scene limits before anything is allocated.

#include <ndrender/core/error.h>

#include <Eigen/Dense>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

struct ColumnName {
  std::string name;
  SourceLocation where;  // the scene key that names it, for messages
};

struct PointColumnsRequest {
  int dim = 0;
  std::vector<ColumnName> coordinates;  // empty: the first `dim` numeric columns
  std::optional<ColumnName> color_by;
  bool color_categories = false;  // read color_by as categories, even if it holds numbers
  std::optional<ColumnName> size_by;
};

struct PointColumns {
  static constexpr std::size_t kMaxCategories = 256;

  std::vector<std::string> names;             // the header's column names
  Eigen::MatrixXd points;                     // dim × rows
  std::vector<double> color_values;           // numeric color_by, one a row
  std::vector<std::uint32_t> color_category;  // categorical color_by: index into categories
  std::vector<std::string> categories;        // in order of first appearance
  std::vector<double> size_values;            // size_by, one a row
  std::string coordinate_names;               // "x0, x1, …": the columns used, for summaries
};

// Whether the file's first row is a header (none of its fields reads as a number).
bool point_file_has_header(const std::string& text);

// Throws InputError (file:line:col, or the request's locations) for a malformed file or request.
PointColumns parse_point_columns(const std::string& text, const std::string& file,
                                 const PointColumnsRequest& request);

}  // namespace ndr
