// What a run of the Gaussian experiment may cost: the values of x, the dimension
// of the Gaussians and their product are refused before the work, with the option to change.
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/experiment/gaussian_experiment.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace ndr {
namespace {

namespace fs = std::filesystem;

std::string error_of(const auto& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ExperimentLimits, StepsAreBoundedBeforeTheSweep) {
  // (1 + 1e-9) / S + 1 values: the sweep's rounding allowance admits one x past 1 (clamped to 1).
  EXPECT_EQ(error_of([] { experiment_xs(1e-9); }),
            "--step 1e-09 gives 1 000 000 002 values of x; expected at most 100 001 (a step of at "
            "least 1e-05)");
  EXPECT_EQ(experiment_xs(1e-5).size(), kMaxSweepValues);
  EXPECT_EQ(experiment_xs(1e-5).back(), 1.0);
  EXPECT_NE(error_of([] { experiment_xs(0.99e-5); }).find("gives 101 011 values of x"),
            std::string::npos);
  EXPECT_EQ(error_of([] { experiment_xs(std::numeric_limits<double>::quiet_NaN()); }),
            "--step nan: expected a number in (0, 1]");
  EXPECT_EQ(error_of([] { experiment_xs(1e-300); }).substr(0, 24), "--step 1e-300 gives 1e+3");
}

// Three CSV sets of `rows` random samples of `dims` values each, in a fresh folder.
class ExperimentLimitsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ndr_experiment_limits_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  GaussianExperimentOptions sets(int rows, int dims) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> value(-1, 1);
    GaussianExperimentOptions o;
    for (fs::path* set : {&o.a, &o.b, &o.middle}) {
      *set = dir_ / (std::to_string(set - &o.a) + ".csv");
      std::ofstream out(*set);
      for (int i = 0; i < rows; ++i)
        for (int j = 0; j < dims; ++j) out << value(random) << (j + 1 < dims ? ',' : '\n');
    }
    return o;
  }

  fs::path dir_;
};

TEST_F(ExperimentLimitsTest, PcaZeroOnWideSamplesIsRefused) {
  GaussianExperimentOptions o = sets(3, kMaxFeatureDims + 1);
  o.pca_components = 0;
  o.step = 0.5;
  EXPECT_EQ(error_of([&] { run_gaussian_experiment(o); }),
            "--pca 0 keeps the 1025 values of a sample: the Gaussians would be 1025-D; expected at "
            "most 1024 dimensions (give --pca K with K ≤ 1024)");
  // At the limit the run goes on, to the fit (3 samples in 1024-D: a singular covariance).
  o = sets(3, kMaxFeatureDims);
  o.pca_components = 0;
  o.step = 0.5;
  EXPECT_NE(error_of([&] { run_gaussian_experiment(o); }).find("is singular"), std::string::npos);
}

TEST_F(ExperimentLimitsTest, ValuesOfXTimesDimensionSquaredIsBounded) {
  GaussianExperimentOptions o = sets(3, kMaxFeatureDims);
  o.pca_components = 0;
  o.step = 0.01;  // 101 × 1024² > 2²⁶
  EXPECT_EQ(error_of([&] { run_gaussian_experiment(o); }),
            "101 values of x in 1024 dimensions cost 105 906 176 (values of x × K²); expected at "
            "most 67 108 864 (a larger --step or a smaller --pca)");
  o.step = 0.02;  // 51 × 1024² ≤ 2²⁶: on to the fit
  EXPECT_NE(error_of([&] { run_gaussian_experiment(o); }).find("is singular"), std::string::npos);
}

TEST_F(ExperimentLimitsTest, MoreComponentsThanTheDataIsRefusedBeforeThePca) {
  GaussianExperimentOptions o = sets(3, 8);
  o.pca_components = 20;
  EXPECT_EQ(error_of([&] { run_gaussian_experiment(o); }),
            "--pca 20: expected 1 to 8 components for 9 samples of dimension 8 (or 0 to keep the "
            "vectors as they are)");
  o.pca_components = 9;  // N − 1 = 8 is the limit as well
  EXPECT_NE(error_of([&] { run_gaussian_experiment(o); }).find("--pca 9: expected 1 to 8"),
            std::string::npos);
}

}  // namespace
}  // namespace ndr
