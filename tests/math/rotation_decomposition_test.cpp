// The fast decomposition (RotationDecomposition::kSymmetricEigen, the default) against the real
// Schur reference (kRealSchur): the same R^x for random rotations up to n = 256 and for the hard
// cases that defeat a naive eigen-solver on (R + Rᵀ)/2 (planes with equal or nearly equal cos θ,
// θ and −θ, near 0, near π, half-turns, −I, coordinate blocks with equal angles). The same check at
// n = 1024 (about 20 s, most of it the reference's RealSchur) is in tests/bench/bench_rotation,
// which prints it with the speed-up; tests/math/rotation_power_test.cpp runs the default path
// alone at n = 1024.
#include <gtest/gtest.h>
#include <ndrender/math/rotation_power.h>

#include <numbers>

#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::block_rotation;
using rotation_testing::max_abs_diff;
using rotation_testing::orthogonality_residual;
using rotation_testing::random_rotation;
using rotation_testing::rotation_in_basis;
using rotation_testing::seeded_engine;

using rotation_testing::kPi;

// Checks the fast path against the reference at several exponents. Tolerances:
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
  // Planes that turn by more than 1e-12: an angle below the coupling threshold kCouplingUlps·n·ε
  // is read as 0 by the fast path (its two eigenvectors are not coupled), not by RealSchur.
  const auto turning = [](const RotationPower& p) {
    return (p.angles().array().abs() > 1e-12).count();
  };
  EXPECT_EQ(turning(fast), turning(reference)) << what;
  for (double x : {-0.7, 0.25, 0.5, 1.0, 1.9}) {
    const Eigen::MatrixXd a = fast.power(x);
    EXPECT_LE(max_abs_diff(a, reference.power(x)), agreement) << what << ", x = " << x;
    EXPECT_LE(orthogonality_residual(a), 1e-12 * n) << what << ", x = " << x;
  }
  if (!snapped) {
    EXPECT_LE(max_abs_diff(fast.power(1.0), r), 1e-12 * n) << what << ": R^1 = R";
  }
}

TEST(RotationDecomposition, MatchesRealSchurForRandomRotations) {
  auto rng = seeded_engine();
  const std::vector<int> sizes = rotation_testing::kSanitized
                                     ? std::vector<int>{1, 2, 3, 4, 5, 8, 17, 64}
                                     : std::vector<int>{1, 2, 3, 4, 5, 8, 17, 64, 127, 256};
  for (int n : sizes) {
    // Several draws where they are cheap: the chance of two close eigenvalues of S grows with n,
    // and small n has few eigenvalues per draw.
    const int draws = n <= 17 ? 20 : n <= 64 ? 3 : 1;
    for (int k = 0; k < draws; ++k) {
      expect_matches_reference(random_rotation(n, rng),
                               "random, n = " + std::to_string(n) + ", draw " + std::to_string(k));
    }
  }
}

TEST(RotationDecomposition, MatchesRealSchurWithManyRepeatedAngles) {
  // Random planes in groups of four sharing one angle (and its negative, which has the same
  // cos θ): S has eigenvalues of multiplicity 8, so the eigensolver's vectors mix four planes
  // and the groups are 8 wide.
  auto rng = seeded_engine();
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  for (int n : rotation_testing::kSanitized ? std::vector<int>{32} : std::vector<int>{32, 128}) {
    std::vector<double> angles;
    while (static_cast<int>(angles.size()) + 4 <= n / 2) {
      const double a = uniform(rng);
      angles.insert(angles.end(), {a, a, -a, -a});
    }
    expect_matches_reference(rotation_in_basis(random_rotation(n, rng), angles),
                             "repeated in fours, n = " + std::to_string(n));
  }
  // Both sides of the cluster size handed to RealSchur of R (more than max(64, n/2) vectors): at
  // n = 128, half the planes at one angle (a cluster of 64, decomposed as a block), and all of
  // them (a cluster of 128, the reference's own decomposition).
  if (!rotation_testing::kSanitized) {
    const int n = 128;
    std::vector<double> half(n / 2, 0.9);
    for (int j = n / 4; j < n / 2; ++j) half[j] = uniform(rng);
    expect_matches_reference(rotation_in_basis(random_rotation(n, rng), half),
                             "half the planes at one angle, n = 128");
    expect_matches_reference(
        rotation_in_basis(random_rotation(n, rng), std::vector<double>(n / 2, 0.9)),
        "isoclinic, n = 128");
  }
}

TEST(RotationDecomposition, MatchesRealSchurOnTheHardCases) {
  auto rng = seeded_engine();
  for (int n : {4, 6, 9, 32}) {
    const Eigen::MatrixXd q = random_rotation(n, rng);
    const std::string at = ", n = " + std::to_string(n);
    // Each case twice: in a random basis (the eigensolver sees a dense S) and in coordinate planes
    // (S is block diagonal, and equal angles give it exactly equal diagonal entries).
    const auto both = [&](const std::vector<double>& angles, const std::string& what,
                          double agreement = 1e-10, bool snapped = false) {
      if (2 * static_cast<int>(angles.size()) > n) return;  // does not fit in n-D
      expect_matches_reference(rotation_in_basis(q, angles), what + at, agreement, snapped);
      expect_matches_reference(block_rotation(n, angles), what + ", coordinate planes" + at,
                               agreement, snapped);
    };
    expect_matches_reference(Eigen::MatrixXd::Identity(n, n), "identity" + at);
    both({1e-8}, "near identity");
    both({1e-8, 2e-8}, "two tiny angles");
    // Below the coupling threshold kCouplingUlps·n·ε (6e-14 at n = 4): the plane is taken as
    // fixed, which moves R^x by at most x·1e-15.
    both({1e-15, 0.3}, "an angle below the coupling threshold");
    both({0.7, 0.7}, "repeated angles");
    both({0.7, 0.7, 0.7}, "three equal angles");
    both({0.7, -0.7}, "θ and −θ (equal cos θ)");
    both({0.7, -0.7 + 1e-9}, "θ and −θ + 1e-9");
    both({0.7, 0.7 + 1e-6}, "θ and θ + 1e-6");
    both({0.7, 0.7 + 1e-9}, "θ and θ + 1e-9");
    both({0.7, 0.7 + 1e-12}, "θ and θ + 1e-12");
    both({0.7, 0.7 + 1e-9, 0.7 - 1e-9}, "three angles 1e-9 apart");
    both({kPi}, "one half-turn");
    both({kPi, kPi}, "two half-turns");
    both({kPi, kPi, 0.5}, "two half-turns and a generic plane");
    both({kPi - 1e-7}, "π − 1e-7");
    // A half-turn beside π − 1e-7: R's eigenvalues −1, −1 and e^{±i(π − 1e-7)} lie within 1e-7,
    // so cutting that 4-D space into W and the plane is conditioned as for ±(π − 1e-7) below, and
    // the paths agree to ~1e-9 in a random basis (measured 0.7e-9 to 2.3e-9 for n = 6 to 32;
    // in coordinate planes both are within 2e-16 of the exact R^x).
    both({kPi, kPi - 1e-7, 1e-8}, "a half-turn, π − 1e-7 and a tiny angle", 1e-8);
    // ±(π − 1e-7): the eigenvalues e^{±iθ} are double and only 2e-7 apart, so an ε change of R
    // mixes their eigenvectors by ~ε/2e-7 and moves R^x by ~1e-9; both paths are that far from the
    // exact answer (measured: 2e-9 and 7e-10 at n = 4), so they can only agree to ~1e-8.
    both({kPi - 1e-7, -(kPi - 1e-7)}, "±(π − 1e-7)", 1e-8);
    both({kPi - 1e-10}, "π − 1e-10 (snapped)", 1e-10, true);
    if (n % 2 == 0) expect_matches_reference(-Eigen::MatrixXd::Identity(n, n), "−I" + at);
    // −I on all but one axis (odd n): every plane a half-turn, and a fixed axis.
    if (n % 2 == 1) both(std::vector<double>(n / 2, kPi), "−I with a fixed axis");
    both(std::vector<double>(n / 2, 1.1), "isoclinic");
    both(std::vector<double>(n / 2, 1e-9), "isoclinic, tiny");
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
