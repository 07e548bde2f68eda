// Gaussian JSON files: round trip with 17 digits, and one-line errors that say where.
#include <gtest/gtest.h>
#include <ndrender/math/gaussian_io.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gaussian_test_support.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

class GaussianIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ndr_gaussian_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  // The message of the InputError that reading `text` throws ("" if none).
  std::string error_of(const std::string& text) {
    try {
      read_gaussian_file(write("g.json", text));
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos)
          << "not one line: " << e.what();
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(GaussianIo, RoundTripIsExact) {
  auto rng = testing::seeded_engine();
  const Gaussian g = testing::random_gaussian(5, rng);
  const fs::path p = dir_ / "out.json";
  write_gaussian_file(p, g);
  const Gaussian back = read_gaussian_file(p);
  // 17 significant digits identify every double uniquely: the round trip is bit-exact.
  EXPECT_EQ(back.mean, g.mean);
  EXPECT_EQ(back.cov, g.cov);
}

TEST_F(GaussianIo, PrintsSeventeenSignificantDigits) {
  const Gaussian g{Eigen::VectorXd::Constant(1, 0.1), Eigen::MatrixXd::Constant(1, 1, 2.0)};
  EXPECT_EQ(gaussian_to_json(g),
            "{\n  \"mean\": [0.10000000000000001],\n  \"cov\": [\n    [2]\n  ]\n}\n");
}

TEST_F(GaussianIo, AcceptsCommentsAndIntegers) {
  const Gaussian g = read_gaussian_file(
      write("c.json", "// a 2-D Gaussian\n{\"mean\": [1, 2], \"cov\": [[2, 0], [0, 1]]}"));
  EXPECT_EQ(g.mean, Eigen::Vector2d(1, 2));
  EXPECT_EQ(g.cov(0, 0), 2);
}

TEST_F(GaussianIo, ErrorsNameTheFileAndWhere) {
  const std::string file = (dir_ / "g.json").string();
  EXPECT_EQ(
      error_of("{\"mean\": [1, 2],\n \"cov\": [[1, 0], [0, 1],]}"),
      file +
          ":2:25: syntax error: a trailing comma before ']' is not allowed (the comma at line "
          "2, column 24); expected another element");
  EXPECT_EQ(error_of("{\"mean\": [1, \"x\"], \"cov\": [[1, 0], [0, 1]]}"),
            file +
                ":1:14: /mean/1: \"mean\"[1] is the string \"x\"; expected a number (in a mean "
                "[μ₁, …, μₙ])");
  EXPECT_EQ(error_of("{\"mean\": [1, 2], \"cov\": [[1, 0], [0]]}"),
            file +
                ":1:34: /cov/1: \"cov\"[1] has 1 numbers; expected 2, as many as the first row "
                "(in a covariance, n rows of n numbers)");
  EXPECT_EQ(error_of("{\"mean\": [1, 2], \"cov\": [[], []]}"),
            file +
                ":1:26: /cov/0: \"cov\"[0] is empty; expected a row of numbers (in a "
                "covariance, n rows of n numbers)");
  EXPECT_EQ(error_of("{\"mean\": [1, 2], \"cov\": [[1, 0]]}"),
            file + ":1:25: /cov: \"cov\" has 1 rows; expected 2, one per entry of the mean");
  EXPECT_EQ(error_of("{\"mean\": [1], \"cov\": [[1]], \"covariance\": 3}"),
            file +
                ":1:29: /covariance: unknown key \"covariance\" in the Gaussian; expected one of "
                "mean, cov");
  EXPECT_EQ(
      error_of("{\"mean\": [1]}"),
      file + ":1:1: the Gaussian has no \"cov\"; expected {\"mean\": […], \"cov\": [[…], …]}");
  EXPECT_EQ(error_of("[1, 2]"),
            file +
                ":1:1: the Gaussian is an array of 2; expected a Gaussian {\"mean\": […], "
                "\"cov\": [[…], …]}");
  EXPECT_EQ(error_of("   \n"), file + ":1:1: the file is empty; expected a JSON value");
  EXPECT_EQ(error_of("{\"mean\": [1e999], \"cov\": [[1]]}"),
            file +
                ":1:11: the number 1e999 is too large for a double; expected a magnitude below "
                "1.8e308");
  EXPECT_EQ(error_of("{\"mean\": [0, 0], \"cov\": [[1, 2], [3, 1]]}"),
            file + ":1:25: /cov: is not symmetric: entry [1][0] = 3 but [0][1] = 2");
  EXPECT_EQ(
      error_of("{\"mean\": [0, 0], \"cov\": [[1, 0], [0, -2]]}"),
      file +
          ":1:25: /cov: is not positive definite (smallest eigenvalue -2); a covariance needs "
          "all eigenvalues > 0");
  // λ_min = 1e-17 > 0, but below 16·n·ε·λ_max ≈ 7e-15: indistinguishable from rounding.
  EXPECT_EQ(error_of("{\"mean\": [0, 0], \"cov\": [[1, 0], [0, 1e-17]]}"),
            file +
                ":1:25: /cov: is numerically singular (eigenvalues from 1e-17 to 1); a covariance "
                "needs all eigenvalues > 0");
  EXPECT_EQ(error_of("{\"mean\": [0, 0], \"cov\": [[1, NaN], [0, 1]]}"),
            file +
                ":1:30: syntax error: found 'N'; expected a value (an object, array, string, "
                "number, true, false or null)");
  EXPECT_EQ(error_of("{\"mean\": [], \"cov\": []}"),
            file + ":1:10: /mean: the mean is empty; expected at least 1 number");
}

// The rules of every JSON input hold in Gaussian files too (core/json_reader.h).
TEST_F(GaussianIo, DuplicateKeysOverflowAndMisspeltKeysAreErrors) {
  const std::string file = (dir_ / "g.json").string();
  EXPECT_EQ(error_of("{\"mean\": [0],\n \"cov\": [[1]],\n \"mean\": [1]}"),
            file +
                ":3:2: /mean: \"mean\" is given twice (first at line 1, column 2); expected "
                "each key once");
  EXPECT_EQ(error_of("{\"mean\": [0], \"cov\": [[-2e308]]}"),
            file +
                ":1:24: the number -2e308 is too large for a double; expected a magnitude "
                "below 1.8e308");
  EXPECT_EQ(error_of("{\"mean\": [0], \"cov\": [[1]], \"men\": [0]}"),
            file +
                ":1:29: /men: unknown key \"men\" in the Gaussian (did you mean \"mean\"?); "
                "expected one of mean, cov");
}

TEST_F(GaussianIo, OnlyRegularFilesAreRead) {
  for (const fs::path& p : {fs::path("/dev/zero"), dir_}) {
    try {
      read_gaussian_file(p);
      FAIL() << p;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_TRUE(m.find("is a device, not a regular file") != std::string::npos ||
                  m.find("is a folder") != std::string::npos)
          << m;
    }
  }
}

TEST_F(GaussianIo, MissingFileIsAnInputError) {
  const std::string file = (dir_ / "nope.json").string();
  try {
    read_gaussian_file(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": cannot find the Gaussian file '" + file + "'; expected an existing file");
  }
}

TEST_F(GaussianIo, EmbeddedGaussiansReportTheirPlace) {
  const JsonDocument scene = JsonDocument::parse(
      R"({"objects": [{"gaussian": {"mean": [0], "cov": [[0]]}}]})", "scene.json", "the scene");
  try {
    gaussian_from_json(*scene.root().member("objects")->operator[](0).member("gaussian"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("scene.json:1:48: /objects/0/gaussian/cov: is not "
                                         "positive definite"),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace ndr
