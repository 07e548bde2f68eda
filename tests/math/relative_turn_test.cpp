// Tests of RelativeTurn (math/relative_turn.h): exp(x·L) for turns of any size, against plane
// rotations in closed form; planes that share an axis; a generic generator.
#include <gtest/gtest.h>
#include <ndrender/math/relative_turn.h>
#include <ndrender/math/rotation_power.h>
#include <ndrender/scene/plane_rotation.h>

#include <numbers>

#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::max_abs_diff;
using rotation_testing::orthogonality_residual;
using rotation_testing::random_rotation;
using rotation_testing::seeded_engine;

using rotation_testing::kPi;

Eigen::MatrixXd planes_matrix(int n, const std::vector<PlaneRotation>& r) {
  return compose_plane_rotations(n, r);
}

TEST(RelativeTurn, DisjointPlanesAreTheProductOfPlaneRotations) {
  // A 5-cube's turn: 360° in planes (0, 4) and (1, 3), and several turns.
  for (const double turns : {1.0, 2.5, -3.0, 10.25}) {
    const double degrees = 360 * turns;
    const RelativeTurn t(5, {{0, 4, degrees * kPi / 180}, {1, 3, -degrees * kPi / 180}});
    for (const double x : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
      const Eigen::MatrixXd expected =
          planes_matrix(5, {{0, 4, x * degrees}, {1, 3, -x * degrees}});
      // cos/sin of angles up to 3700° agree to a few ulps of the angle.
      EXPECT_LT(max_abs_diff(t.at(x), expected), 1e-12) << turns << " turns, x = " << x;
    }
  }
}

TEST(RelativeTurn, QuarterOfAFullTurnIsNinetyDegrees) {
  const RelativeTurn full(4, {{0, 3, 2 * kPi}});
  // R(90°) written directly: the exact matrix, to 1e-12 (cos/sin of 2π·x to a few ulps).
  Eigen::MatrixXd ninety = Eigen::MatrixXd::Identity(4, 4);
  ninety(0, 0) = ninety(3, 3) = 0;
  ninety(3, 0) = 1;   // e_0 → e_3
  ninety(0, 3) = -1;  // e_3 → −e_0
  EXPECT_LT(max_abs_diff(full.at(0.25), ninety), 1e-12);
  EXPECT_LT(max_abs_diff(full.at(1.0), Eigen::MatrixXd::Identity(4, 4)), 1e-12);
  EXPECT_EQ(full.at(0.0), Eigen::MatrixXd::Identity(4, 4));
}

TEST(RelativeTurn, RepeatedAndReversedPlanesAddTheirAngles) {
  // [0, 1, a], [1, 0, b], [0, 1, c] is one plane turning by a − b + c.
  const RelativeTurn t(3, {{0, 1, 1.0}, {1, 0, 0.25}, {0, 1, 2.0}});
  EXPECT_LT(max_abs_diff(t.at(0.7), planes_matrix(3, {{0, 1, 0.7 * 2.75 * 180 / kPi}})), 1e-13);
  EXPECT_EQ(t.angles().size(), 1);
  // Cancelling angles leave no turn at all.
  const RelativeTurn none(3, {{0, 2, 1.0}, {2, 0, 1.0}});
  EXPECT_EQ(none.angles().size(), 0);
  EXPECT_EQ(none.at(0.5), Eigen::MatrixXd::Identity(3, 3));
}

TEST(RelativeTurn, PlanesSharingAnAxisAreOneSubgroupOfTheSummedGenerator) {
  // [[0, 1, θ], [1, 2, θ]]: L e₀ = θe₁, L e₁ = θ(e₂ − e₀), L e₂ = −θe₁. One plane, spanned by e₁
  // and (e₂ − e₀)/√2, turns by √2·θ, and (e₀ + e₂)/√2 is fixed (relative_turn.h).
  const double theta = 1.3 * 2 * kPi;  // more than a full turn
  const RelativeTurn t(3, {{0, 1, theta}, {1, 2, theta}});
  ASSERT_EQ(t.angles().size(), 1);
  EXPECT_NEAR(std::abs(t.angles()(0)), std::sqrt(2.0) * theta, 1e-12);
  const Eigen::Vector3d fixed = Eigen::Vector3d(1, 0, 1) / std::sqrt(2.0);
  const Eigen::Vector3d u = Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d v = Eigen::Vector3d(-1, 0, 1) / std::sqrt(2.0);
  for (const double x : {0.1, 0.4, 1.0}) {
    const Eigen::MatrixXd r = t.at(x);
    // Schur of a 3×3 normal matrix: rounding of a few ulps of θ√2 ≈ 11.
    EXPECT_LT((r * fixed - fixed).norm(), 1e-13);
    const double phi = std::sqrt(2.0) * theta * x;
    EXPECT_LT((r * u - (std::cos(phi) * u + std::sin(phi) * v)).norm(), 1e-12) << x;
    EXPECT_LT(orthogonality_residual(r), 1e-13);
  }
  // It is not the product of the two plane rotations.
  EXPECT_GT(max_abs_diff(t.at(1.0), planes_matrix(3, {{0, 1, 468}, {1, 2, 468}})), 0.1);
}

TEST(RelativeTurn, GenericGeneratorMatchesTheExponential) {
  auto rng = seeded_engine();
  for (const int n : {2, 3, 5, 8}) {
    const Eigen::MatrixXd r = random_rotation(n, rng);
    const Eigen::MatrixXd log = RotationPower(r).log();
    // Scaling a principal log by 3 gives angles up to 3π: exp(x·3L) = R^{3x}.
    const RelativeTurn t(Eigen::MatrixXd(3.0 * log));
    for (const double x : {0.2, 0.5, 1.0}) {
      EXPECT_LT(max_abs_diff(t.at(x), RotationPower(r).power(3 * x)), 1e-11) << n << " " << x;
    }
    EXPECT_LT(max_abs_diff(t.at(1.0), r * r * r), 1e-11);
  }
}

}  // namespace
}  // namespace ndr
