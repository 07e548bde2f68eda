// R^x at the CLI: `ndrender interp rotation` (the real executable,
// NDRENDER_EXE) matches the independent reference (complex diagonalisation) to 1e-9 in the largest
// absolute entry for random rotations with n ≤ 64 and x ∈ [−1, 2], half-turns included, and its
// output stays orthogonal to 1e-12·n.
#include <gtest/gtest.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/math/matrix_io.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <numbers>

#include "reference_rotation_power.h"
#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::max_abs_diff;
using rotation_testing::orthogonality_residual;
using rotation_testing::random_rotation;
using rotation_testing::rotation_in_basis;
using rotation_testing::seeded_engine;

using rotation_testing::kPi;

// Runs a command and returns its stdout; fails the test on a non-zero exit.
std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "cannot run " << command;
    return out;
  }
  char buf[4096];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, got);
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << command;
  return out;
}

class InterpRotationCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("ndr_rotation_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const Eigen::MatrixXd& m) {
    const auto path = dir_ / name;
    write_file_atomically(path, format_matrix(m));
    return path.string();
  }

  std::filesystem::path dir_;
};

TEST_F(InterpRotationCli, MatchesTheIndependentReference) {
  auto rng = seeded_engine();
  std::uniform_real_distribution<double> exponent(-1.0, 2.0);
  // Each run of the executable costs a process start (about 0.5 s with its shared libraries), so
  // the cases are few: per n a random relative rotation B·Aᵀ and one or two half-turn planes in a
  // random basis, each at one x; x cycles through the ends of [−1, 2], ½ and random values.
  const std::vector<double> fixed_x = {-1.0, 2.0, 0.5};
  int run_count = 0;
  for (int n : {1, 2, 3, 4, 7, 16, 64}) {
    std::vector<Eigen::MatrixXd> relatives = {random_rotation(n, rng)};
    if (n >= 2) relatives.push_back(rotation_in_basis(random_rotation(n, rng), {kPi}));
    if (n >= 6) relatives.push_back(rotation_in_basis(random_rotation(n, rng), {0.4, kPi, kPi}));
    for (const Eigen::MatrixXd& relative : relatives) {
      const double x = run_count < 3 ? fixed_x[run_count] : exponent(rng);
      // Every third run goes without --from (A = I) and powers the relative rotation itself.
      const bool with_from = (run_count++ % 3) != 2;
      const Eigen::MatrixXd a = random_rotation(n, rng);
      const Eigen::MatrixXd b = relative * a;
      const std::string fa = write("a.txt", a), fb = write("b.txt", b);
      const std::string fr = write("r.txt", relative);
      char at[64];
      std::snprintf(at, sizeof at, "%.17g", x);
      const std::string command = std::string(NDRENDER_EXE) + " interp rotation " +
                                  (with_from ? "--from " + fa + " --to " + fb : "--to " + fr) +
                                  " --at " + at;
      const Eigen::MatrixXd got = parse_matrix_text(run(command), "stdout");
      // The CLI reads the files back exactly (17 digits), so the reference powers the same B·Aᵀ.
      const Eigen::MatrixXd expected =
          with_from ? Eigen::MatrixXd(reference::rotation_power(b * a.transpose(), x) * a)
                    : reference::rotation_power(relative, x);
      ASSERT_EQ(got.rows(), n) << command;
      // 1e-9 in the largest absolute entry (both algorithms are exact to rounding, about n·ε);
      // SO(n) to 1e-12·n (a product of O(n)-term sums of unit-size terms).
      EXPECT_LE(max_abs_diff(got, expected), 1e-9) << command;
      EXPECT_LE(orthogonality_residual(got), 1e-12 * n) << command;
    }
  }
}

}  // namespace
}  // namespace ndr
