#include <gtest/gtest.h>
#include <ndrender/geometry/point_columns_reader.h>

#include <string>

namespace ndr {
namespace {

PointColumnsRequest request(int dim) {
  PointColumnsRequest r;
  r.dim = dim;
  return r;
}

std::string message(const std::string& text, const PointColumnsRequest& r) {
  try {
    parse_point_columns(text, "p.csv", r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kTable = "id,x,label,y,z,size\nA,1,cat,2,3,0.5\nB,4,dog,5,6,1.5\nC,7,cat,8,9,2\n";

TEST(PointColumnsReader, TakesTheFirstNumericColumnsByDefault) {
  const PointColumns c = parse_point_columns(kTable, "p.csv", request(3));
  ASSERT_EQ(c.points.rows(), 3);
  ASSERT_EQ(c.points.cols(), 3);
  EXPECT_EQ(c.points(0, 0), 1);  // x
  EXPECT_EQ(c.points(1, 0), 2);  // y: "label" is skipped
  EXPECT_EQ(c.points(2, 2), 9);  // z
  EXPECT_EQ(c.coordinate_names, "x, y, z");
}

TEST(PointColumnsReader, ReadsNamedColumnsCategoriesAndSizes) {
  PointColumnsRequest r = request(2);
  r.coordinates = {{"z", {}}, {"x", {}}};
  r.color_by = ColumnName{"label", {}};
  r.size_by = ColumnName{"size", {}};
  const PointColumns c = parse_point_columns(kTable, "p.csv", r);
  EXPECT_EQ(c.points(0, 1), 6);
  EXPECT_EQ(c.points(1, 1), 4);
  EXPECT_EQ(c.categories, (std::vector<std::string>{"cat", "dog"}));
  EXPECT_EQ(c.color_category, (std::vector<std::uint32_t>{0, 1, 0}));
  EXPECT_EQ(c.size_values, (std::vector<double>{0.5, 1.5, 2}));
  // Numbers read as categories when asked.
  r.color_by = ColumnName{"size", {}};
  r.color_categories = true;
  EXPECT_EQ(parse_point_columns(kTable, "p.csv", r).categories.size(), 3u);
}

TEST(PointColumnsReader, ErrorsNameTheColumnAndTheRow) {
  PointColumnsRequest r = request(3);
  r.size_by = ColumnName{"label", {}};
  EXPECT_EQ(message(kTable, r),
            "p.csv:2:5: column \"label\" is 'cat' in row 1; expected a finite number (size_by)");
  r.size_by = ColumnName{"sise", {}};
  EXPECT_EQ(
      message(kTable, r),
      "<input>: column \"sise\" is not in 'p.csv' (did you mean \"size\"?); expected one of its "
      "columns: id, x, label, y, z, size");
  EXPECT_EQ(message("x,y\n1,2\n3,oops\n", request(2)),
            "p.csv:3:3: column \"y\" is 'oops' in row 2; expected a finite number (a coordinate)");
  EXPECT_EQ(
      message("x,y\n1,2\n3\n", request(2)),
      "p.csv:3:2: row 2 has 1 fields; expected 2, one for each column of the header (line 1)");
  EXPECT_EQ(message("x,label\n1,a\n", request(2)),
            "p.csv:2:1: the first point has 1 numeric columns but the scene's dim is 2; expected "
            "at least 2 (or name them with \"columns\")");
  EXPECT_NE(message("1,2\n3,4\n", request(2)).find("has no header row"), std::string::npos);
}

// A name given to two columns is an error at the second, naming both fields: whether the column is
// asked for or not, next to each other or not, with any separator.
TEST(PointColumnsReader, AColumnNamedTwiceIsAnError) {
  EXPECT_EQ(message("x,y,x\n1,2,3\n", request(2)),
            "p.csv:1:5: column \"x\" is named twice in the header (fields 1 and 3); expected a "
            "name of its own for each column");
  PointColumnsRequest r = request(2);
  r.color_by = ColumnName{"v", {}};
  EXPECT_EQ(message("a b v v\n1 2 3 4\n", r),
            "p.csv:1:7: column \"v\" is named twice in the header (fields 3 and 4); expected a "
            "name of its own for each column");
  EXPECT_NE(message("x;y;z;w;label;z\n1;2;3;4;a;5\n", request(4)).find("(fields 3 and 6)"),
            std::string::npos);
  // Names that differ only in case are different names.
  EXPECT_EQ(parse_point_columns("x,X\n1,2\n", "p.csv", request(2)).names.size(), 2u);
}

TEST(PointColumnsReader, KnowsAHeader) {
  EXPECT_TRUE(point_file_has_header("# c\nx,y\n1,2\n"));
  EXPECT_FALSE(point_file_has_header("1,2\n"));
  EXPECT_FALSE(point_file_has_header("inf,x\n"));
}

}  // namespace
}  // namespace ndr
