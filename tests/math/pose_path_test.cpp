// Tests of PosePath with the paper's piecewise geodesic (eq. 13): closed form per time, keys hit
// exactly, holding outside the keys, and bad keys.
#include <gtest/gtest.h>
#include <ndrender/math/pose_path.h>

#include <numbers>

#include "reference_rotation_power.h"
#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::max_abs_diff;
using rotation_testing::orthogonality_residual;
using rotation_testing::plane;
using rotation_testing::random_rotation;
using rotation_testing::seeded_engine;

using rotation_testing::kPi;

PoseKey key(double t, const Eigen::MatrixXd& r, const Eigen::VectorXd& p) {
  return {t, Pose{r, p}};
}

std::vector<PoseKey> random_keys(int n, int count, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::vector<PoseKey> keys;
  for (int i = 0; i < count; ++i) {
    keys.push_back(key(2.0 * i + (i % 2) * 0.5, random_rotation(n, rng),
                       Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); })));
  }
  return keys;
}

TEST(InterpolationNames, RoundTrip) {
  for (auto m : {RotationInterpolation::kGeodesic, RotationInterpolation::kCatmullRom,
                 RotationInterpolation::kBSpline}) {
    EXPECT_EQ(parse_rotation_interpolation(to_string(m)), m);
  }
  EXPECT_EQ(to_string(RotationInterpolation::kCatmullRom), "catmull-rom");
  EXPECT_FALSE(parse_rotation_interpolation("linear").has_value());
}

TEST(PosePathGeodesic, EmptyAndSingleKeyPaths) {
  const PosePath empty;
  EXPECT_EQ(empty.at(3.0, 4).rotation, Eigen::MatrixXd::Identity(4, 4));
  EXPECT_EQ(empty.at(3.0, 4).translation, Eigen::VectorXd::Zero(4));
  auto rng = seeded_engine();
  const auto keys = random_keys(3, 1, rng);
  const PosePath one(keys);
  EXPECT_EQ(one.at(-5).rotation, keys[0].pose.rotation);
  EXPECT_EQ(one.at(5).translation, keys[0].pose.translation);
}

TEST(PosePathGeodesic, MatchesEquationThirteenBetweenKeys) {
  auto rng = seeded_engine();
  for (int n : {2, 3, 4, 7, 16}) {
    const auto keys = random_keys(n, 4, rng);
    const PosePath path(keys);
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      const PoseKey& a = keys[k];
      const PoseKey& b = keys[k + 1];
      for (double x : {0.0, 0.25, 0.5, 0.9}) {
        const double t = a.time + x * (b.time - a.time);
        const Pose pose = path.at(t);
        // Eq. 13 with the independent reference power: R = (R_b R_aᵀ)^x R_a.
        const Eigen::MatrixXd expected =
            reference::rotation_power(b.pose.rotation * a.pose.rotation.transpose(), x) *
            a.pose.rotation;
        EXPECT_LE(max_abs_diff(pose.rotation, expected), 1e-12 * n) << "n = " << n << " t = " << t;
        EXPECT_LE(orthogonality_residual(pose.rotation), 1e-12 * n);
        EXPECT_LE(
            max_abs_diff(pose.translation, (1 - x) * a.pose.translation + x * b.pose.translation),
            1e-14);
      }
    }
  }
}

TEST(PosePathGeodesic, HitsKeysExactlyAndHoldsOutside) {
  auto rng = seeded_engine();
  const auto keys = random_keys(5, 3, rng);
  const PosePath path(keys);
  for (const PoseKey& k : keys) {
    EXPECT_EQ(path.at(k.time).rotation, k.pose.rotation);
    EXPECT_EQ(path.at(k.time).translation, k.pose.translation);
  }
  EXPECT_EQ(path.at(keys.front().time - 10).rotation, keys.front().pose.rotation);
  EXPECT_EQ(path.at(keys.back().time + 10).rotation, keys.back().pose.rotation);
  // Just before the last key the path is within rounding of it (continuity at the end).
  EXPECT_LE(max_abs_diff(path.at(std::nextafter(keys.back().time, 0.0)).rotation,
                         keys.back().pose.rotation),
            1e-12);
}

TEST(PosePathGeodesic, AnglesMoveLinearlyInAPlane) {
  // 2-D keys at angles 0, 1, 3 (the second segment turns by 2 rad): the angle is piecewise linear.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  const PosePath path({key(0, plane(0), zero), key(1, plane(1), zero), key(2, plane(3), zero)});
  EXPECT_LE(max_abs_diff(path.at(0.5).rotation, plane(0.5)), 1e-15);
  EXPECT_LE(max_abs_diff(path.at(1.25).rotation, plane(1.5)), 1e-15);
  EXPECT_LE(max_abs_diff(path.at(1.75).rotation, plane(2.5)), 1e-15);
}

TEST(PosePathGeodesic, HalfTurnSegmentFollowsTheRule) {
  // From I to diag(−1, −1, 1): the relative rotation is a half-turn in (e₁, e₂), taken as +π from
  // e₁ towards e₂, so the midpoint is R₂(π/2) ⊕ 1.
  Eigen::MatrixXd b = Eigen::MatrixXd::Identity(3, 3);
  b(0, 0) = b(1, 1) = -1;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  const PosePath path({key(0, Eigen::MatrixXd::Identity(3, 3), zero), key(1, b, zero)});
  Eigen::MatrixXd expected = Eigen::MatrixXd::Identity(3, 3);
  expected.topLeftCorner(2, 2) = plane(kPi / 2);
  EXPECT_LE(max_abs_diff(path.at(0.5).rotation, expected), 1e-15);
}

TEST(PosePathGeodesic, RejectsBadKeys) {
  const Eigen::VectorXd z3 = Eigen::VectorXd::Zero(3);
  const Eigen::MatrixXd i3 = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_THROW(PosePath({key(0, i3, z3), key(0, i3, z3)}), InputError) << "times not increasing";
  EXPECT_THROW(PosePath({key(0, i3, z3), key(1, Eigen::MatrixXd::Identity(2, 2), z3)}), InputError);
  EXPECT_THROW(PosePath({key(0, i3, z3), key(1, 2.0 * i3, z3)}), RotationError);
  EXPECT_THROW(PosePath({key(0, i3, Eigen::VectorXd::Zero(2))}), InputError);
}

}  // namespace
}  // namespace ndr
