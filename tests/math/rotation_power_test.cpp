// Tests of RotationPower (paper eqs. 7-12) and rotation_exp: the power laws over many dimensions,
// closed forms in 2-D, 3-D and 4-D, the named hard cases, and the half-turn rule.
#include <gtest/gtest.h>
#include <ndrender/math/rotation_power.h>

#include <cstdlib>
#include <numbers>

#include "reference_rotation_power.h"
#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::block_rotation;
using rotation_testing::max_abs_diff;
using rotation_testing::orthogonality_residual;
using rotation_testing::plane;
using rotation_testing::random_rotation;
using rotation_testing::rotation_in_basis;
using rotation_testing::seeded_engine;

using rotation_testing::kPi;
const std::vector<double> kExponents = {-0.5, 0.0, 0.3, 1.0, 1.7};

// The accuracy bound for a product of O(n)-term sums of unit-size terms: 1e-12·n.
double tolerance_for(int n) { return 1e-12 * n; }

Eigen::MatrixXd identity(int n) { return Eigen::MatrixXd::Identity(n, n); }

// --- Power laws over n ∈ {1…8, 16, 64, 256} and x ∈ {−0.5, 0, 0.3, 1, 1.7} ---

class RotationPowerLaws : public ::testing::TestWithParam<int> {};

TEST_P(RotationPowerLaws, HoldForRandomRotations) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const Eigen::MatrixXd r = random_rotation(n, rng);
  const RotationPower p(r);
  const double tol = tolerance_for(n);
  EXPECT_EQ(p.dim(), n);
  EXPECT_LE(max_abs_diff(p.power(0), identity(n)), tol) << "R^0 = I";
  EXPECT_LE(max_abs_diff(p.power(1), r), tol) << "R^1 = R";
  std::vector<Eigen::MatrixXd> powers;
  for (double x : kExponents) {
    const Eigen::MatrixXd rx = p.power(x);
    EXPECT_LE(orthogonality_residual(rx), tol) << "x = " << x;
    EXPECT_NEAR(rx.determinant(), 1.0, tol) << "x = " << x;
    powers.push_back(rx);
  }
  for (std::size_t i = 0; i < kExponents.size(); ++i) {
    for (std::size_t j = 0; j < kExponents.size(); ++j) {
      const double x = kExponents[i], y = kExponents[j];
      EXPECT_LE(max_abs_diff(powers[i] * powers[j], p.power(x + y)), tol)
          << "R^x R^y = R^(x+y) for x = " << x << ", y = " << y;
    }
  }
}

TEST_P(RotationPowerLaws, BasisAndAnglesReconstructTheRotation) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const Eigen::MatrixXd r = random_rotation(n, rng);
  const RotationPower p(r);
  const Eigen::MatrixXd& b = p.basis();
  const Eigen::VectorXd& theta = p.angles();
  ASSERT_EQ(theta.size(), n / 2);
  EXPECT_LE(orthogonality_residual(b), tolerance_for(n));
  EXPECT_NEAR(b.determinant(), 1.0, tolerance_for(n)) << "R'' is a rotation (eq. 9)";
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    EXPECT_GT(theta(j), -kPi);
    EXPECT_LE(theta(j), kPi);
  }
  // Eq. 9: R = R''·R'(θ)·R''ᵀ.
  const std::vector<double> angles(theta.data(), theta.data() + theta.size());
  EXPECT_LE(max_abs_diff(rotation_in_basis(b, angles), r), tolerance_for(n));
}

TEST_P(RotationPowerLaws, LogIsSkewAndExpInvertsIt) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const Eigen::MatrixXd r = random_rotation(n, rng);
  const RotationPower p(r);
  const Eigen::MatrixXd l = p.log();
  EXPECT_EQ(max_abs_diff(l, -l.transpose()), 0.0) << "log is exactly skew";
  EXPECT_LE(max_abs_diff(rotation_exp(l), r), tolerance_for(n));
  // R^x = exp(x·L) (eq. 3 in real form).
  EXPECT_LE(max_abs_diff(rotation_exp(0.3 * l), p.power(0.3)), tolerance_for(n));
}

TEST_P(RotationPowerLaws, ApplyPowerMatchesThePowerMatrix) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const RotationPower p(random_rotation(n, rng));
  std::normal_distribution<double> normal;
  // Column counts below n take the plane-by-plane path, those at and above n form R^x first.
  for (int k : {1, 3, n, 2 * n}) {
    const Eigen::MatrixXd pts = Eigen::MatrixXd::NullaryExpr(n, k, [&] { return normal(rng); });
    for (double x : {0.3, 1.7}) {
      // Points have norm about √n, so the bound scales by that too.
      EXPECT_LE(max_abs_diff(p.apply_power(x, pts), p.power(x) * pts),
                tolerance_for(n) * std::sqrt(n))
          << "k = " << k << ", x = " << x;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, RotationPowerLaws,
                         ::testing::Values(1, 2, 3, 4, 5, 6, 7, 8, 16, 64, 256));

// --- Closed forms ---

TEST(RotationPowerClosedForm, TwoDimensionalAngleScales) {
  for (double alpha : {0.1, 1.0, -2.0, 3.0, -3.1}) {
    const RotationPower p(plane(alpha));
    ASSERT_EQ(p.angles().size(), 1);
    // The basis may be any orientation of the plane; the angle then has either sign.
    const double sign = p.basis().determinant() > 0 ? 1.0 : -1.0;
    EXPECT_NEAR(sign * p.angles()(0), alpha, 1e-15);
    for (double x : kExponents) {
      EXPECT_LE(max_abs_diff(p.power(x), plane(x * alpha)), 1e-15) << alpha << " " << x;
    }
  }
}

TEST(RotationPowerClosedForm, ThreeDimensionalAxisAngleRodrigues) {
  auto rng = seeded_engine();
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
    axis.normalize();
    const double alpha = std::uniform_real_distribution<double>(0.01, kPi - 0.01)(rng);
    Eigen::Matrix3d k;
    k << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    // Rodrigues: R(φ) = I + sin φ·K + (1 − cos φ)·K².
    auto rodrigues = [&](double phi) -> Eigen::MatrixXd {
      return Eigen::Matrix3d::Identity() + std::sin(phi) * k + (1 - std::cos(phi)) * k * k;
    };
    const RotationPower p(rodrigues(alpha));
    for (double x : kExponents) {
      EXPECT_LE(max_abs_diff(p.power(x), rodrigues(x * alpha)), 1e-14) << "x = " << x;
    }
    EXPECT_LE(max_abs_diff(p.log(), alpha * k), 1e-14);
  }
}

TEST(RotationPowerClosedForm, FourDimensionalDoubleRotation) {
  auto rng = seeded_engine();
  for (const auto& [alpha, beta] : std::vector<std::pair<double, double>>{
           {0.4, 1.3}, {2.9, -0.7}, {1.0, 1.0}, {-2.5, 2.5}, {0.0, 1.2}}) {
    const Eigen::MatrixXd q = random_rotation(4, rng);
    const RotationPower p(rotation_in_basis(q, {alpha, beta}));
    for (double x : kExponents) {
      EXPECT_LE(max_abs_diff(p.power(x), rotation_in_basis(q, {x * alpha, x * beta})), 1e-13)
          << alpha << ", " << beta << ", x = " << x;
    }
  }
}

// --- Named hard cases ---

TEST(RotationPowerHardCases, Identity) {
  for (int n : {1, 2, 3, 4, 9}) {
    const RotationPower p(identity(n));
    EXPECT_EQ(p.rotating_planes(), 0);
    EXPECT_EQ(p.power(0.3), identity(n)) << "exactly I";
    EXPECT_EQ(p.log(), Eigen::MatrixXd::Zero(n, n));
    EXPECT_EQ(p.angles(), Eigen::VectorXd::Zero(n / 2));
  }
}

TEST(RotationPowerHardCases, NearIdentity) {
  auto rng = seeded_engine();
  const double eps = 1e-8;
  for (int n : {2, 3, 5, 8}) {
    const Eigen::MatrixXd q = random_rotation(n, rng);
    const Eigen::MatrixXd r = rotation_in_basis(q, {eps});
    const RotationPower p(r);
    // The log is 1e-8-sized; absolute accuracy near 1e-16·n (not relative to R) shows that the
    // small angle was not lost to cancellation.
    Eigen::MatrixXd generator = Eigen::MatrixXd::Zero(n, n);
    generator(1, 0) = eps;
    generator(0, 1) = -eps;
    EXPECT_LE(max_abs_diff(p.log(), q * generator * q.transpose()), 1e-15 * n) << "n = " << n;
    for (double x : kExponents) {
      EXPECT_LE(max_abs_diff(p.power(x), rotation_in_basis(q, {x * eps})), 1e-15 * n);
    }
  }
}

TEST(RotationPowerHardCases, ExactlyPiInOnePlane) {
  // diag(−1, −1, 1): W = span(e₁, e₂), turned by +π from e₁ towards e₂, so R^½ = R₂(π/2) ⊕ 1.
  Eigen::MatrixXd r = identity(3);
  r(0, 0) = r(1, 1) = -1;
  const RotationPower p(r);
  EXPECT_EQ(p.angles()(0), kPi);
  Eigen::MatrixXd expected = identity(3);
  expected.topLeftCorner(2, 2) = plane(kPi / 2);
  EXPECT_LE(max_abs_diff(p.power(0.5), expected), 1e-15);
  EXPECT_LE(orthogonality_residual(p.power(0.5)), 1e-15)
      << "Eigen's MatrixPower is off by about 1.4 here";
  EXPECT_LE(max_abs_diff(p.power(0.5) * p.power(0.5), r), 1e-15);
}

TEST(RotationPowerHardCases, ExactlyPiInTwoPlanes) {
  // Half-turns in the planes (e₁, e₃) and (e₂, e₄) are the same matrix as in (e₁, e₂), (e₃, e₄):
  // −I on span(e₁…e₄). The rule pairs by the canonical basis: (e₁, e₂), (e₃, e₄).
  Eigen::MatrixXd r = identity(5);
  for (int i = 0; i < 4; ++i) r(i, i) = -1;
  const RotationPower p(r);
  EXPECT_EQ(p.angles()(0), kPi);
  EXPECT_EQ(p.angles()(1), kPi);
  const Eigen::MatrixXd expected = block_rotation(5, {kPi * 0.3, kPi * 0.3});
  EXPECT_LE(max_abs_diff(p.power(0.3), expected), 1e-15);
}

TEST(RotationPowerHardCases, MinusIdentityInFourAndSixDimensions) {
  for (int n : {4, 6}) {
    const RotationPower p(-identity(n));
    for (double x : kExponents) {
      const Eigen::MatrixXd expected = block_rotation(n, std::vector<double>(n / 2, kPi * x));
      EXPECT_LE(max_abs_diff(p.power(x), expected), 1e-15) << "n = " << n << ", x = " << x;
    }
  }
}

TEST(RotationPowerHardCases, PiMinusOneEMinusSeven) {
  // Not a half-turn: 1e-7 from π is far above kHalfTurnAngle, so the plane keeps its Schur basis
  // and its exact angle, and R^1 = R. Both directions of turn are checked.
  auto rng = seeded_engine();
  for (double angle : {kPi - 1e-7, -(kPi - 1e-7)}) {
    for (int n : {2, 3, 6}) {
      const Eigen::MatrixXd q = random_rotation(n, rng);
      const RotationPower p(rotation_in_basis(q, {angle}));
      for (double x : kExponents) {
        EXPECT_LE(max_abs_diff(p.power(x), rotation_in_basis(q, {x * angle})), 1e-13)
            << "angle " << angle << ", n = " << n << ", x = " << x;
      }
    }
  }
}

TEST(RotationPowerHardCases, RepeatedAngles) {
  auto rng = seeded_engine();
  const Eigen::MatrixXd q = random_rotation(9, rng);
  const std::vector<double> angles = {0.7, 0.7, 0.7, -2.0};
  const RotationPower p(rotation_in_basis(q, angles));
  for (double x : kExponents) {
    std::vector<double> scaled;
    for (double a : angles) scaled.push_back(x * a);
    EXPECT_LE(max_abs_diff(p.power(x), rotation_in_basis(q, scaled)), 1e-13) << "x = " << x;
  }
}

TEST(RotationPowerHardCases, NonAdjacentMinusOneBlocks) {
  // diag(−1, 1, −1) is already triangular, so RealSchur returns the −1 eigenvalues as 1×1 blocks
  // with a +1 between them. They pair into the plane (e₁, e₃), turned by +π from e₁ towards e₃.
  Eigen::MatrixXd r = identity(3);
  r(0, 0) = r(2, 2) = -1;
  const RotationPower p(r);
  Eigen::MatrixXd expected = identity(3);
  expected(0, 0) = expected(2, 2) = 0;
  expected(2, 0) = 1;   // e₁ ↦ e₃
  expected(0, 2) = -1;  // e₃ ↦ −e₁
  EXPECT_LE(max_abs_diff(p.power(0.5), expected), 1e-15);
}

TEST(RotationPowerHardCases, NearlySplitHalfTurnIsSnappedToPlusPi) {
  // Within kHalfTurnAngle of ±π, a plane is a half-turn: the rule's +π from e₁ towards e₂,
  // whichever way the input leaned and whether RealSchur split the block or not.
  for (double angle : {kPi - 1e-15, -kPi + 1e-15, kPi - 1e-11, -kPi + 1e-11}) {
    const RotationPower p(plane(angle));
    EXPECT_EQ(p.angles()(0), kPi) << angle;
    EXPECT_LE(max_abs_diff(p.power(0.5), plane(kPi / 2)), 1e-10) << angle;
  }
}

TEST(RotationPowerHalfTurns, AreCanonicalInRandomBases) {
  // The same rotation, built two ways that differ only in how its −1 eigenspace is spanned, must
  // give the same R^x: the rule depends on W only, not on what the Schur iteration returned.
  auto rng = seeded_engine();
  for (int n : {6, 7, 10, 16}) {
    const Eigen::MatrixXd q = random_rotation(n, rng);
    Eigen::MatrixXd mix = identity(n);
    mix.topLeftCorner(4, 4) = random_rotation(4, rng);  // a different basis of the same W
    const std::vector<double> angles = {kPi, kPi, 0.9};
    const Eigen::MatrixXd r1 = rotation_in_basis(q, angles);
    const Eigen::MatrixXd r2 = rotation_in_basis(q * mix, angles);
    ASSERT_LE(max_abs_diff(r1, r2), 1e-14);
    const RotationPower p1(r1), p2(r2);
    EXPECT_EQ(p1.rotating_planes(), 3);
    for (double x : kExponents) {
      EXPECT_LE(max_abs_diff(p1.power(x), p2.power(x)), 1e-12) << "n = " << n << ", x = " << x;
      EXPECT_LE(max_abs_diff(p1.power(x), reference::rotation_power(r1, x)), 1e-12);
    }
    EXPECT_LE(max_abs_diff(p1.power(0.5) * p1.power(0.5), r1), 1e-13);
    EXPECT_LE(orthogonality_residual(p1.power(0.5)), 1e-13);
  }
}

TEST(RotationPowerHalfTurns, HalfTurnPlanesComeFromTheCanonicalBasis) {
  auto rng = seeded_engine();
  const int n = 8;
  const Eigen::MatrixXd q = random_rotation(n, rng);
  const RotationPower p(rotation_in_basis(q, {0.5, kPi, kPi}));
  ASSERT_EQ(p.rotating_planes(), 3);
  // Planes: the generic one first, then the half-turns, built from the canonical basis of
  // W = span(q₃ … q₆).
  const Eigen::MatrixXd canonical = canonical_subspace_basis(q.middleCols(2, 4));
  EXPECT_LE(max_abs_diff(p.basis().middleCols(2, 4), canonical), 1e-13);
  // Canonical: orthonormal, positive along the eᵢ it came from (e₁ first).
  EXPECT_LE(orthogonality_residual(canonical), 1e-14);
  EXPECT_GT(canonical(0, 0), 0);
}

TEST(RotationPowerHalfTurns, CanonicalBasisSkipsDirectionsAlreadyCovered) {
  // W = span((e₁ + e₂)/√2, e₃) in 5-D: P_W·e₂ is parallel to P_W·e₁ and is skipped, e₃ is next.
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(5, 2);
  w(0, 0) = w(1, 0) = std::sqrt(0.5);
  w(2, 1) = 1;
  const Eigen::MatrixXd rotated = w * plane(0.8);  // the same W, another orthonormal basis
  const Eigen::MatrixXd c = canonical_subspace_basis(rotated);
  EXPECT_LE(max_abs_diff(c, w), 1e-15);
}

// --- Errors ---

TEST(RotationPowerErrors, RejectsNonRotations) {
  Eigen::MatrixXd reflection = identity(3);
  reflection(2, 2) = -1;
  EXPECT_THROW(RotationPower{reflection}, RotationError);
  EXPECT_THROW(RotationPower{Eigen::MatrixXd(2, 3)}, RotationError);
  EXPECT_THROW(RotationPower{2.0 * identity(2)}, RotationError);
#ifndef NDEBUG
  // Points of another dimension are the caller's bug: a debug check, not an input error.
  const RotationPower p(identity(3));
  EXPECT_DEATH(p.apply_power(0.5, Eigen::MatrixXd::Zero(4, 2)), "points.rows");
#endif
}

TEST(RotationExp, RejectsNonSkewMatrices) {
  EXPECT_THROW(rotation_exp(identity(3)), InputError);
#ifndef NDEBUG
  EXPECT_DEATH(rotation_exp(Eigen::MatrixXd(2, 3)), "skew.rows");  // a caller's bug
#endif
  EXPECT_EQ(rotation_exp(Eigen::MatrixXd::Zero(4, 4)), identity(4));
}

TEST(RotationExp, LargeAnglesWrapAround) {
  // exp turns by any angle, not only the principal one: exp(3π·J) = R₂(π) = −I₂.
  Eigen::MatrixXd s(2, 2);
  s << 0, -3 * kPi, 3 * kPi, 0;
  EXPECT_LE(max_abs_diff(rotation_exp(s), -identity(2)), 1e-14);
}

// --- Against the independent reference (complex diagonalisation): n ≤ 64, x ∈ [−1, 2], half-turns

TEST(RotationPowerReference, MatchesComplexDiagonalisation) {
  auto rng = seeded_engine();
  std::uniform_real_distribution<double> exponent(-1.0, 2.0);
  for (int n : {1, 2, 3, 4, 5, 6, 7, 8, 11, 16, 32, 64}) {
    std::vector<Eigen::MatrixXd> cases = {random_rotation(n, rng)};
    if (n >= 2) cases.push_back(rotation_in_basis(random_rotation(n, rng), {kPi}));
    if (n >= 6) cases.push_back(rotation_in_basis(random_rotation(n, rng), {1.1, kPi, kPi}));
    if (n >= 4 && n % 2 == 0) cases.push_back(-identity(n));
    for (const Eigen::MatrixXd& r : cases) {
      const RotationPower p(r);
      for (double x : {-1.0, -0.5, 0.0, 0.5, 1.0, 2.0, exponent(rng), exponent(rng)}) {
        // 1e-9 in the largest absolute entry: both algorithms are exact to rounding (about n·ε),
        // so any real error fails.
        EXPECT_LE(max_abs_diff(p.power(x), reference::rotation_power(r, x)), 1e-9)
            << "n = " << n << ", x = " << x;
      }
    }
  }
}

// --- Large n, up to 1024 ---
// Two cases at n = 1024: a structured rotation whose Schur form is cheap (its planes lie in
// coordinate planes) but which exercises every path: 300 generic planes, 142 scattered
// non-adjacent −1 eigenvalues paired by the rule, and fixed axes; and a dense random rotation
// (about 10 s of RealSchur). Both are skipped under the sanitizers (minutes there).

TEST(RotationPowerLarge, StructuredDimension1024) {
  if (rotation_testing::kSanitized) GTEST_SKIP() << "n = 1024 runs in the unsanitised build only";
  const int n = 1024;
  auto rng = seeded_engine();
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  Eigen::MatrixXd r = identity(n);
  Eigen::MatrixXd expected_half = identity(n);  // R^½
  for (int k = 0; k < 300; ++k) {
    const double a = angle(rng);
    r.block<2, 2>(2 * k, 2 * k) = plane(a);
    expected_half.block<2, 2>(2 * k, 2 * k) = plane(a / 2);
  }
  // −1 on every third axis from 600 on: 142 of them, not adjacent. The rule pairs them in order,
  // (e₆₀₀, e₆₀₃), (e₆₀₆, e₆₀₉), …, each turned by +π from the first towards the second.
  std::vector<int> minus_one;
  for (int i = 600; i < n; i += 3) minus_one.push_back(i);
  ASSERT_EQ(minus_one.size() % 2, 0u);
  for (std::size_t k = 0; k < minus_one.size(); k += 2) {
    const int i = minus_one[k], j = minus_one[k + 1];
    r(i, i) = r(j, j) = -1;
    expected_half(i, i) = expected_half(j, j) = 0;
    expected_half(j, i) = 1;
    expected_half(i, j) = -1;
  }
  const RotationPower p(r);
  EXPECT_EQ(p.rotating_planes(), 300 + 71);
  const Eigen::MatrixXd half = p.power(0.5);
  EXPECT_LE(max_abs_diff(half, expected_half), 1e-14);
  EXPECT_LE(orthogonality_residual(half), tolerance_for(n));
  EXPECT_LE(max_abs_diff(p.power(0.3) * p.power(0.7), r), tolerance_for(n));
}

TEST(RotationPowerLarge, DenseDimension1024) {
  if (rotation_testing::kSanitized) GTEST_SKIP() << "n = 1024 runs in the unsanitised build only";
  const int n = 1024;
  auto rng = seeded_engine();
  const Eigen::MatrixXd r = random_rotation(n, rng);
  const RotationPower p(r);
  const Eigen::MatrixXd a = p.power(0.3);
  EXPECT_LE(orthogonality_residual(a), tolerance_for(n));
  EXPECT_LE(max_abs_diff(a * p.power(0.7), r), tolerance_for(n));
}

}  // namespace
}  // namespace ndr
