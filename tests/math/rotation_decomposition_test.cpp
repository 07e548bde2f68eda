// The fast decomposition (RotationDecomposition::kSymmetricEigen, the default) against the real
// Schur reference (kRealSchur): the same R^x for random rotations up to n = 1024 and for the hard
// cases that defeat a naive eigen-solver on (R + Rᵀ)/2 (planes with equal or nearly equal cos θ,
// θ and −θ, near 0, near π, half-turns, −I).
#include <gtest/gtest.h>

#include <numbers>

#include "math/rotation_power.h"
#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::block_rotation;
using rotation_testing::max_abs_diff;
using rotation_testing::orthogonality_residual;
using rotation_testing::random_rotation;
using rotation_testing::rotation_in_basis;
using rotation_testing::seeded_engine;

constexpr double kPi = std::numbers::pi;

// Checks the fast path against the reference at several exponents. Tolerances (issue 16):
// agreement 1e-10 in the largest entry (both are backward stable; what differs is the rounding of
// two different eigensolvers, ~n·ε, and the dropped couplings below kCouplingUlps·n·ε), and
// orthogonality of R^x within 1e-12·n (a product of O(n)-term sums of unit-size terms).
// `agreement` is looser only where R itself fixes R^x less well (said at the call), and `snapped`
// marks a plane within kHalfTurnAngle of π, which both paths turn by exactly π (so R^1 differs
// from R by up to that angle).
void expect_matches_reference(const Eigen::MatrixXd& r, const std::string& what,
                              double agreement = 1e-10, bool snapped = false) {
  const int n = static_cast<int>(r.rows());
  const RotationPower fast(r, {}, RotationDecomposition::kSymmetricEigen);
  const RotationPower reference(r, {}, RotationDecomposition::kRealSchur);
  EXPECT_EQ(fast.rotating_planes(), reference.rotating_planes()) << what;
  for (double x : {-0.7, 0.25, 0.5, 1.0, 1.9}) {
    const Eigen::MatrixXd a = fast.power(x);
    EXPECT_LE(max_abs_diff(a, reference.power(x)), agreement) << what << ", x = " << x;
    EXPECT_LE(orthogonality_residual(a), 1e-12 * n) << what << ", x = " << x;
  }
  if (!snapped) EXPECT_LE(max_abs_diff(fast.power(1.0), r), 1e-12 * n) << what << ": R^1 = R";
}

TEST(RotationDecomposition, MatchesRealSchurForRandomRotations) {
  auto rng = seeded_engine();
  const std::vector<int> sizes = rotation_testing::kSanitized
                                     ? std::vector<int>{1, 2, 3, 4, 5, 8, 17, 64}
                                     : std::vector<int>{1, 2, 3, 4, 5, 8, 17, 64, 256, 1024};
  for (int n : sizes) {
    expect_matches_reference(random_rotation(n, rng), "random, n = " + std::to_string(n));
  }
}

TEST(RotationDecomposition, MatchesRealSchurOnTheHardCases) {
  auto rng = seeded_engine();
  for (int n : {4, 6, 9, 32}) {
    const Eigen::MatrixXd q = random_rotation(n, rng);
    const auto in_basis = [&](const std::vector<double>& angles) {
      return rotation_in_basis(q, angles);
    };
    const std::string at = ", n = " + std::to_string(n);
    expect_matches_reference(Eigen::MatrixXd::Identity(n, n), "identity" + at);
    expect_matches_reference(in_basis({1e-8}), "near identity" + at);
    expect_matches_reference(in_basis({1e-8, 2e-8}), "two tiny angles" + at);
    expect_matches_reference(in_basis({0.7, 0.7}), "repeated angles" + at);
    expect_matches_reference(in_basis({0.7, -0.7}), "θ and −θ (equal cos θ)" + at);
    expect_matches_reference(in_basis({0.7, -0.7 + 1e-9}), "θ and −θ + 1e-9" + at);
    expect_matches_reference(in_basis({0.7, 0.7 + 1e-9}), "θ and θ + 1e-9" + at);
    expect_matches_reference(in_basis({kPi}), "one half-turn" + at);
    expect_matches_reference(in_basis({kPi, kPi}), "two half-turns" + at);
    expect_matches_reference(in_basis({kPi - 1e-7}), "π − 1e-7" + at);
    // ±(π − 1e-7): the eigenvalues e^{±iθ} are double and only 2e-7 apart, so an ε change of R
    // mixes their eigenvectors by ~ε/2e-7 and moves R^x by ~1e-9; both paths are that far from the
    // exact answer (measured: 2e-9 and 7e-10 at n = 4), so they can only agree to ~1e-8.
    expect_matches_reference(in_basis({kPi - 1e-7, -(kPi - 1e-7)}), "±(π − 1e-7)" + at, 1e-8);
    expect_matches_reference(in_basis({kPi - 1e-10}), "π − 1e-10 (snapped)" + at, 1e-10, true);
    if (n % 2 == 0) expect_matches_reference(-Eigen::MatrixXd::Identity(n, n), "−I" + at);
    std::vector<double> isoclinic(n / 2, 1.1);
    expect_matches_reference(in_basis(isoclinic), "isoclinic" + at);
  }
}

TEST(RotationDecomposition, HalfTurnPlanesAreTheCanonicalOnes) {
  // The half-turn rule depends only on the −1 eigenspace W, so both paths return the same
  // half-turn columns of basis(), whatever the eigensolver returned inside W.
  auto rng = seeded_engine();
  const Eigen::MatrixXd r = rotation_in_basis(random_rotation(8, rng), {0.4, kPi, kPi});
  const RotationPower fast(r, {}, RotationDecomposition::kSymmetricEigen);
  const RotationPower reference(r, {}, RotationDecomposition::kRealSchur);
  ASSERT_EQ(fast.rotating_planes(), 3);
  ASSERT_EQ(reference.rotating_planes(), 3);
  EXPECT_LE(max_abs_diff(fast.basis().middleCols(2, 4), reference.basis().middleCols(2, 4)), 1e-12);
  EXPECT_DOUBLE_EQ(fast.angles()(1), kPi);
  EXPECT_DOUBLE_EQ(fast.angles()(2), kPi);
}

TEST(RotationDecomposition, StructuredBlocksStaySmall) {
  // A rotation already in coordinate planes: S is block diagonal with distinct cos θ, so every
  // group is one plane and the result is exact to rounding.
  const Eigen::MatrixXd r = block_rotation(10, {0.1, -0.2, 0.3, -2.9, 3.0});
  const RotationPower fast(r);
  EXPECT_EQ(fast.rotating_planes(), 5);
  EXPECT_LE(max_abs_diff(fast.power(2.0), block_rotation(10, {0.2, -0.4, 0.6, -5.8, 6.0})), 1e-14);
}

}  // namespace
}  // namespace ndr
