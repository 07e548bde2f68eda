#include "geometry/point_set_reader.h"

#include <gtest/gtest.h>

#include <filesystem>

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

TEST(PointSetReader, ReadsTheCommittedTorus) {
  const Eigen::MatrixXd p =
      read_point_set(std::filesystem::path(NDRENDER_SOURCE_DIR) / "scenes/data/clifford_torus.csv");
  EXPECT_EQ(p.rows(), 4);
  EXPECT_EQ(p.cols(), 1200);
  // Points of the Clifford torus lie on the unit 3-sphere; the file has 9 significant digits.
  for (Eigen::Index i = 0; i < p.cols(); ++i) EXPECT_NEAR(p.col(i).norm(), 1.0, 1e-8);
}

TEST(PointSetReader, ReportsRaggedRowsBadNumbersAndEmptyFiles) {
  const auto message = [](const std::string& text) -> std::string {
    try {
      parse_point_set(text, "p.csv");
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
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

}  // namespace
}  // namespace ndr
