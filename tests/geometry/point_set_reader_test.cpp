#include <gtest/gtest.h>
#include <ndrender/geometry/point_set_reader.h>
#include <ndrender/scene/scene_limits.h>

#include <filesystem>
#include <string>

namespace ndr {
namespace {

TEST(PointSetReader, ReadsCsvAndWhitespaceWithHeaderAndComments) {
  const Eigen::MatrixXd p =
      parse_point_set("# comment\nx,y,z\n1,2,3\n  4 5 6 # trailing\n\n7,\t8, 9e-1\n", "p.csv");
  ASSERT_EQ(p.rows(), 3);
  ASSERT_EQ(p.cols(), 3);
  EXPECT_EQ(p(0, 0), 1);
  EXPECT_EQ(p(1, 1), 5);
  EXPECT_EQ(p(2, 2), 0.9);
}

// Lines of separators only, comment lines and CR line ends hold no point; the last line may lack
// its newline (the reader counts the points before it reads them).
TEST(PointSetReader, CountsOnlyLinesWithTokens) {
  const Eigen::MatrixXd p =
      parse_point_set("1 2\n ,; \t\r\n# c\n  # c2\n\v\f\n3 4\r\n5,6", "p.csv");
  ASSERT_EQ(p.cols(), 3);
  EXPECT_EQ(p(0, 1), 3);
  EXPECT_EQ(p(1, 2), 6);
}

TEST(PointSetReader, ReadsTheCommittedTorus) {
  const Eigen::MatrixXd p =
      read_point_set(std::filesystem::path(NDRENDER_SOURCE_DIR) / "scenes/data/clifford_torus.csv");
  EXPECT_EQ(p.rows(), 4);
  EXPECT_EQ(p.cols(), 1200);
  // Points of the Clifford torus lie on the unit 3-sphere; the file has 9 significant digits.
  for (Eigen::Index i = 0; i < p.cols(); ++i) EXPECT_NEAR(p.col(i).norm(), 1.0, 1e-8);
}

std::string message(const std::string& text) {
  try {
    parse_point_set(text, "p.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PointSetReader, ReportsRaggedRowsBadNumbersAndEmptyFiles) {
  EXPECT_EQ(message("1,2\n3\n"),
            "p.csv:2:2: this point has 1 coordinates; expected 2, like the first point (line 1)");
  EXPECT_EQ(message("1,2\n3,4,5\n"),
            "p.csv:2:5: this point has 3 coordinates; expected 2, like the first point (line 1)");
  EXPECT_EQ(message("1,2\n3,nan\n"),
            "p.csv:2:3: 'nan' is not a finite number; expected a coordinate");
  EXPECT_EQ(
      message("# nothing\nx,y\n"),
      "p.csv:1:1: the point file has no points; expected one point a line, e.g. '0.5, 1, -2, 0'");
}

// A first row is a header only when none of its fields reads as a number (so "inf,0,0" is
// a point, not a header).
TEST(PointSetReader, AFirstRowIsAHeaderOnlyWithoutNumbers) {
  EXPECT_EQ(parse_point_set("x0,x1,label\n1,2,3\n", "p.csv").cols(), 1);
  EXPECT_EQ(parse_point_set("x y\n1 2\n3 4\n", "p.csv").cols(), 2);
  EXPECT_EQ(message("inf,0,0\n1,2,3\n"),
            "p.csv:1:1: 'inf' is not a finite number; expected a coordinate");
  EXPECT_EQ(message("x,1,2\n1,2,3\n"),
            "p.csv:1:1: 'x' is not a finite number; expected a coordinate");
  EXPECT_EQ(message("NaN, label\n1,2\n"),
            "p.csv:1:1: 'NaN' is not a finite number; expected a coordinate");
  EXPECT_EQ(message("2, label\n1,2\n"),
            "p.csv:1:4: 'label' is not a finite number; expected a coordinate");
  EXPECT_EQ(message("x,y\n1e999,0\n"),
            "p.csv:2:1: '1e999' is not a finite number; expected a coordinate");
  // Columns count code points, and echoed fields are escaped.
  EXPECT_EQ(message("1,2,3\n0,\xc3\xa9\xc3\xa9,x\n"),
            "p.csv:2:3: '\xc3\xa9\xc3\xa9' is not a finite number; expected a coordinate");
  EXPECT_EQ(message("1,2,3\n\xc3\xa9\xc3\xa9,1,2,x\n"),
            "p.csv:2:8: this point has 4 coordinates; expected 3, like the first point (line 1)");
  EXPECT_EQ(message("1,2,3\n0,1,\x1b[31m\n"),
            "p.csv:2:5: '\\x1b[31m' is not a finite number; expected a coordinate");
}

// The number of points is checked against the vertex limit before the points are allocated.
TEST(PointSetReader, PointsAtAndBeyondTheVertexLimit) {
  const auto max = static_cast<std::size_t>(kMaxVertices);
  std::string points;
  points.reserve(2 * (max + 1));
  for (std::size_t i = 0; i < max; ++i) points += "0\n";
  EXPECT_EQ(parse_point_set(points, "p.csv").cols(), static_cast<Eigen::Index>(max));
  EXPECT_EQ(message(points + "1\n"),
            "p.csv:1:1: the file has 16 777 217 points; expected at most 16 777 216, the "
            "renderer's vertex limit");
}

}  // namespace
}  // namespace ndr
