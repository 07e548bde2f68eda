// Gaussian JSON files: round trip with 17 digits, and one-line errors that say where.
#include "math/gaussian_io.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(error_of("{\"mean\": [1, 2],\n \"cov\": [[1, 0], [0, 1],]}"),
            file +
                ":2:25: syntax error while parsing value - unexpected ']'; expected '[', '{', or a "
                "literal");
  EXPECT_EQ(error_of("{\"mean\": [1, \"x\"], \"cov\": [[1, 0], [0, 1]]}"),
            file + ": /mean/1: expected a number, got string");
  EXPECT_EQ(error_of("{\"mean\": [1, 2], \"cov\": [[1, 0], [0]]}"),
            file + ": /cov/1: has 1 entries; expected 2");
  EXPECT_EQ(error_of("{\"mean\": [1, 2], \"cov\": [[1, 0]]}"),
            file + ": /cov: has 1 rows; expected 2 to match the mean's 2 entries");
  EXPECT_EQ(error_of("{\"mean\": [1], \"cov\": [[1]], \"covariance\": 3}"),
            file + ": /covariance: unknown key; a Gaussian has only \"mean\" and \"cov\"");
  EXPECT_EQ(error_of("{\"mean\": [1]}"), file + ": missing key \"cov\"");
  EXPECT_EQ(error_of("[1, 2]"),
            file + ": expected an object {\"mean\": [...], \"cov\": [[...], ...]}, got array");
  EXPECT_EQ(error_of("   \n"), file + ": the file is empty; expected a JSON object");
  EXPECT_EQ(error_of("{\"mean\": [1e999], \"cov\": [[1]]}"),
            file + ": number overflow parsing '1e999'; expected finite numbers");
  EXPECT_EQ(error_of("{\"mean\": [0, 0], \"cov\": [[1, 2], [3, 1]]}"),
            file + ": /cov: is not symmetric: entry [1][0] = 3 but [0][1] = 2");
  EXPECT_EQ(error_of("{\"mean\": [0, 0], \"cov\": [[1, 0], [0, -2]]}"),
            file +
                ": /cov: is not positive definite (smallest eigenvalue -2); a covariance needs all "
                "eigenvalues > 0");
  // λ_min = 1e-17 > 0, but below 16·n·ε·λ_max ≈ 7e-15: indistinguishable from rounding.
  EXPECT_EQ(error_of("{\"mean\": [0, 0], \"cov\": [[1, 0], [0, 1e-17]]}"),
            file +
                ": /cov: is numerically singular (eigenvalues from 1e-17 to 1); a covariance needs "
                "all eigenvalues > 0");
  EXPECT_EQ(error_of("{\"mean\": [0, 0], \"cov\": [[1, NaN], [0, 1]]}"),
            file + ":1:30: syntax error while parsing value - invalid literal; last read: '1, N'");
  EXPECT_EQ(error_of("{\"mean\": [], \"cov\": []}"),
            file + ": /mean: the mean is empty; expected at least 1 number");
}

TEST_F(GaussianIo, MissingFileIsAnInputError) {
  try {
    read_gaussian_file(dir_ / "nope.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "nope.json").string() + ": cannot open the file (No such file or directory)");
  }
}

TEST_F(GaussianIo, EmbeddedGaussiansReportTheirJsonPath) {
  const nlohmann::json scene =
      nlohmann::json::parse(R"({"objects": [{"gaussian": {"mean": [0], "cov": [[0]]}}]})");
  SourceLocation where;
  where.file = "scene.json";
  where.json_path = "/objects/0/gaussian";
  try {
    gaussian_from_json(scene["objects"][0]["gaussian"], where);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("scene.json: /objects/0/gaussian/cov: is not positive definite"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ndr
