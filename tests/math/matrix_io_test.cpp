// Tests of the matrix text format of the CLI (math/matrix_io.h).
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/math/matrix_io.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

#include "rotation_test_support.h"

namespace ndr {
namespace {

std::string message_of(const std::string& text) {
  try {
    parse_matrix_text(text, "m.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MatrixText, ParsesRowsCommentsAndBlankLines) {
  const Eigen::MatrixXd m = parse_matrix_text(
      "# a comment\n  # indented comment\n\n 1  -2.5e0\t+3\r\n4 5 6\n7 8 9", "m.txt");
  Eigen::MatrixXd expected(3, 3);
  expected << 1, -2.5, 3, 4, 5, 6, 7, 8, 9;
  EXPECT_EQ(m, expected);
}

TEST(MatrixText, NonFiniteNumbersParseForTheRotationCheck) {
  const Eigen::MatrixXd m = parse_matrix_text("nan inf\n0 1\n", "m.txt");
  EXPECT_TRUE(std::isnan(m(0, 0)));
  EXPECT_TRUE(std::isinf(m(0, 1)));
}

TEST(MatrixText, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(message_of("1 0\n0 1x\n"),
            "m.txt:2:3: cannot read '1x' as a number (expected n lines of n numbers separated by "
            "spaces)");
  EXPECT_EQ(message_of("1 0 0\n# c\n0 1\n"),
            "m.txt:3: this row has 2 numbers but the row on line 1 has 3 (the matrix is not "
            "square: expected n lines of n numbers)");
  EXPECT_EQ(message_of(""),
            "m.txt: no matrix: the input is empty or only comments (expected n lines of n "
            "numbers)");
  EXPECT_EQ(message_of("# only\n\n"), message_of(""));
  EXPECT_NE(message_of("1e999 0\n0 1\n").find("m.txt:1:1: the number '1e999' is out of the range"),
            std::string::npos);
}

TEST(MatrixText, ShortestTextRoundTripsExactly) {
  auto rng = rotation_testing::seeded_engine();
  const Eigen::MatrixXd r = rotation_testing::random_rotation(7, rng);
  const std::string text = format_matrix(r);
  EXPECT_EQ(parse_matrix_text(text, "out"), r);
  EXPECT_EQ(format_matrix(Eigen::MatrixXd::Identity(2, 2)), "1 0\n0 1\n");
  // The shortest text, not 17 digits: 0.1 is "0.1", not "0.10000000000000001".
  Eigen::MatrixXd m(1, 4);
  m << 0.1, -0.5, 1e-16, 123456789.0;
  EXPECT_EQ(format_matrix(m), "0.1 -0.5 1e-16 123456789\n");
}

TEST(MatrixText, EveryDoubleRoundTripsBitForBit) {
  // Extremes (the longest texts, subnormals, −0) and random bit patterns of finite doubles.
  const double lim[] = {std::numeric_limits<double>::max(),
                        std::numeric_limits<double>::lowest(),
                        std::numeric_limits<double>::min(),
                        -std::numeric_limits<double>::min(),
                        std::numeric_limits<double>::denorm_min(),
                        -2.2250738585072014e-308,
                        -0.0,
                        0.7071067811865476,
                        5e-324};
  std::mt19937_64 bits(20261225u);
  std::printf("seed 20261225\n");
  Eigen::MatrixXd m(40, 25);
  for (Eigen::Index k = 0; k < m.size(); ++k) {
    double v;
    if (k < static_cast<Eigen::Index>(std::size(lim))) {
      v = lim[k];
    } else {
      do {
        const std::uint64_t b = bits();
        std::memcpy(&v, &b, sizeof v);
      } while (!std::isfinite(v));
    }
    m(k % m.rows(), k / m.rows()) = v;
  }
  const Eigen::MatrixXd back = parse_matrix_text(format_matrix(m), "out");
  ASSERT_EQ(back.rows(), m.rows());
  ASSERT_EQ(back.cols(), m.cols());
  for (Eigen::Index k = 0; k < m.size(); ++k) {
    EXPECT_EQ(std::memcmp(&back(k), &m(k), sizeof(double)), 0) << m(k);
  }
}

TEST(MatrixFile, MissingFileAndFolderAreInputErrors) {
  try {
    read_matrix_file("/nonexistent/R.txt");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/R.txt: cannot find the matrix file '/nonexistent/R.txt'; expected "
                 "an existing file");
  }
  // Only regular files are read (core/input_file.h): a folder or a device is an error before any
  // read, never an endless read of /dev/zero.
  for (const std::string& path :
       {std::filesystem::temp_directory_path().string(), std::string("/dev/zero")}) {
    try {
      read_matrix_file(path);
      ADD_FAILURE() << path;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_TRUE(m.find("is a folder") != std::string::npos ||
                  m.find("is a device, not a regular file") != std::string::npos)
          << m;
    }
  }
}

TEST(MatrixFile, ReadsAFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("ndr_matrix_io_test_" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream out(path);
    out << "0 -1\n1 0\n";
  }
  const Eigen::MatrixXd m = read_matrix_file(path.string());
  std::filesystem::remove(path);
  Eigen::MatrixXd expected(2, 2);
  expected << 0, -1, 1, 0;
  EXPECT_EQ(m, expected);
}

}  // namespace
}  // namespace ndr
