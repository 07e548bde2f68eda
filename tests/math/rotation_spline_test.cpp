// Tests of the rotation splines (math/rotation_spline.h) through PosePath, for
// n ∈ {3, 4, 7, 16}: angular velocity continuous at the keys (and acceleration for the B-spline),
// Catmull-Rom through its keys, the geodesic with two keys, results in SO(n), half-turn segments
// by the documented rule.
#include <gtest/gtest.h>
#include <ndrender/math/pose_path.h>

#include <numbers>

#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::max_abs_diff;
using rotation_testing::orthogonality_residual;
using rotation_testing::plane;
using rotation_testing::random_rotation;
using rotation_testing::rotation_in_basis;
using rotation_testing::seeded_engine;

using rotation_testing::kPi;
constexpr RotationInterpolation kSplines[] = {RotationInterpolation::kCatmullRom,
                                              RotationInterpolation::kBSpline};

// Keys of a random walk in SO(n) × ℝⁿ: each step turns by a random generator of size about 1 rad
// (so consecutive keys are well inside the principal range), at non-uniform times.
std::vector<PoseKey> random_walk_keys(int n, int count, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> step(0.6, 1.6);
  std::vector<PoseKey> keys;
  Eigen::MatrixXd r = random_rotation(n, rng);
  double t = 0;
  for (int i = 0; i < count; ++i) {
    keys.push_back({t, Pose{r, Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); })}});
    Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
    const Eigen::MatrixXd skew = 0.5 * (a - a.transpose());
    r = rotation_exp(skew * (1.0 / skew.norm() * std::sqrt(2.0))) * r;  // ‖generator‖ ≈ 1 rad
    t += step(rng);
  }
  return keys;
}

// Body angular velocity over [t, t + h] by finite differences: log(R(t)ᵀ R(t + h)) / h.
Eigen::MatrixXd velocity(const PosePath& path, double t, double h) {
  const Eigen::MatrixXd a = path.at(t).rotation;
  const Eigen::MatrixXd b = path.at(t + h).rotation;
  return RotationPower(a.transpose() * b, RotationTolerance{1e-8}).log() / h;
}

// The largest jump, over the interior keys, between the one-sided velocity estimates.
double velocity_jump(const PosePath& path, double h) {
  double jump = 0;
  const auto& keys = path.keys();
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const double t = keys[i].time;
    jump = std::max(jump, max_abs_diff(velocity(path, t - h, h), velocity(path, t, h)));
  }
  return jump;
}

// The largest jump of the one-sided acceleration estimates at the interior keys.
double acceleration_jump(const PosePath& path, double h) {
  double jump = 0;
  const auto& keys = path.keys();
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const double t = keys[i].time;
    const Eigen::MatrixXd left = (velocity(path, t - h, h) - velocity(path, t - 2 * h, h)) / h;
    const Eigen::MatrixXd right = (velocity(path, t + h, h) - velocity(path, t, h)) / h;
    jump = std::max(jump, max_abs_diff(left, right));
  }
  return jump;
}

class RotationSplineDims : public ::testing::TestWithParam<int> {};

TEST_P(RotationSplineDims, AngularVelocityIsContinuousAtKeys) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const auto keys = random_walk_keys(n, 5, rng);
  // h = 1e-5: the one-sided estimates differ by O(h·|angular acceleration|) ≈ 1e-4 for a C¹ curve
  // (accelerations are O(1-10) for 1-rad steps), while rounding adds about 1e-15·n/h ≈ 1e-9. A kink
  // gives O(1): the geodesic path, checked first, shows that the test can fail.
  const double h = 1e-5;
  EXPECT_GT(velocity_jump(PosePath(keys, RotationInterpolation::kGeodesic), h), 0.05)
      << "the piecewise geodesic has velocity jumps at its keys";
  for (auto method : kSplines) {
    EXPECT_LE(velocity_jump(PosePath(keys, method), h), 2e-3) << to_string(method) << ", n = " << n;
  }
}

TEST_P(RotationSplineDims, BSplineAccelerationIsContinuousAtKeys) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const auto keys = random_walk_keys(n, 5, rng);
  // h = 1e-3: one-sided second differences differ by O(h·|jerk|) ≈ 1e-2 for a C² curve, rounding
  // adds about 1e-15·n/h² ≈ 1e-8; Catmull-Rom (only C¹) has O(1) jumps, which shows the test can
  // fail.
  const double h = 1e-3;
  EXPECT_GT(acceleration_jump(PosePath(keys, RotationInterpolation::kCatmullRom), h), 0.2);
  EXPECT_LE(acceleration_jump(PosePath(keys, RotationInterpolation::kBSpline), h), 0.06) << n;
}

TEST_P(RotationSplineDims, CatmullRomHitsItsKeysExactly) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const auto keys = random_walk_keys(n, 5, rng);
  const PosePath path(keys, RotationInterpolation::kCatmullRom);
  for (const PoseKey& k : keys) {
    EXPECT_EQ(path.at(k.time).rotation, k.pose.rotation);
    EXPECT_EQ(path.at(k.time).translation, k.pose.translation);
  }
}

TEST_P(RotationSplineDims, BSplineApproximatesButStartsAndEndsAtTheKeys) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const auto keys = random_walk_keys(n, 5, rng);
  const PosePath path(keys, RotationInterpolation::kBSpline);
  // Continuous into the holds: just inside the ends the curve is at the end keys (to the motion
  // over 1e-9 of time plus rounding).
  EXPECT_LE(max_abs_diff(path.at(keys.front().time + 1e-9).rotation, keys.front().pose.rotation),
            1e-8);
  EXPECT_LE(max_abs_diff(path.at(keys.back().time - 1e-9).rotation, keys.back().pose.rotation),
            1e-8);
  EXPECT_LE(
      max_abs_diff(path.at(keys.back().time - 1e-9).translation, keys.back().pose.translation),
      1e-8);
  // Approximating: an interior key is not on the curve (1-rad steps put it well off).
  EXPECT_GT(max_abs_diff(path.at(keys[2].time).rotation, keys[2].pose.rotation), 1e-3);
}

TEST_P(RotationSplineDims, ResultsStayInSpecialOrthogonalGroup) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const auto keys = random_walk_keys(n, 5, rng);
  for (auto method : kSplines) {
    const PosePath path(keys, method);
    for (double t = keys.front().time; t <= keys.back().time; t += 0.137) {
      const Eigen::MatrixXd r = path.at(t).rotation;
      // SO(n) membership to 1e-12·n: a product of O(n)-term sums of unit-size terms.
      EXPECT_LE(orthogonality_residual(r), 1e-12 * n) << to_string(method) << " t = " << t;
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12 * n);
    }
  }
}

TEST_P(RotationSplineDims, TwoKeysGiveTheGeodesic) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const Eigen::MatrixXd r0 = random_rotation(n, rng);
  // A generic relative rotation, and one with a half-turn plane (the documented rule must carry
  // over to every scheme).
  const std::vector<double> half_turn_angles =
      n >= 4 ? std::vector<double>{kPi, 0.5} : std::vector<double>{kPi};
  for (const Eigen::MatrixXd& relative :
       {random_rotation(n, rng), rotation_in_basis(random_rotation(n, rng), half_turn_angles)}) {
    const std::vector<PoseKey> keys = {{1.0, Pose{r0, Eigen::VectorXd::Zero(n)}},
                                       {3.5, Pose{relative * r0, Eigen::VectorXd::Ones(n)}}};
    const PosePath geodesic(keys, RotationInterpolation::kGeodesic);
    for (auto method : kSplines) {
      const PosePath path(keys, method);
      for (double t = 1.0; t <= 3.5; t += 0.125) {
        const Pose a = path.at(t), b = geodesic.at(t);
        // Same path and the same timing; a few products of rounding-level errors apart.
        EXPECT_LE(max_abs_diff(a.rotation, b.rotation), 1e-12 * n)
            << to_string(method) << " t " << t;
        EXPECT_LE(max_abs_diff(a.translation, b.translation), 1e-14);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, RotationSplineDims, ::testing::Values(3, 4, 7, 16));

// Keys that all turn one plane commute, so the splines reduce to the scalar schemes on the angle.
// In 2-D, with translation (φ, 0) at each key, the rotation must be R₂(p_x(t)): the Lie-algebra
// scheme and its Euclidean twin agree.
TEST(RotationSplinePlane, MatchesTheEuclideanSchemeOnTheAngle) {
  const std::vector<double> times = {0, 1, 2.5, 3, 4.2};
  const std::vector<double> angles = {0, 1.2, 0.3, 2.9, 3.5};  // steps of less than π
  std::vector<PoseKey> keys;
  for (std::size_t i = 0; i < times.size(); ++i) {
    keys.push_back({times[i], Pose{plane(angles[i]), Eigen::Vector2d(angles[i], 0)}});
  }
  for (auto method : kSplines) {
    const PosePath path(keys, method);
    for (double t = 0; t <= 4.2; t += 0.05) {
      const Pose p = path.at(t);
      EXPECT_LE(max_abs_diff(p.rotation, plane(p.translation.x())), 1e-14) << to_string(method);
    }
  }
}

TEST(RotationSplinePlane, CatmullRomIsTheCubicHermiteOfTheAngle) {
  // Uniform keys at angles 0, 2, 1: tangents (one-sided at the ends) 2, (2 − 1)/2 = 0.5, −1.
  const std::vector<double> angles = {0, 2, 1};
  std::vector<PoseKey> keys;
  for (int i = 0; i < 3; ++i)
    keys.push_back({double(i), Pose{plane(angles[i]), Eigen::Vector2d::Zero()}});
  const PosePath path(keys, RotationInterpolation::kCatmullRom);
  auto hermite = [](double p0, double p1, double m0, double m1, double x) {
    const double x2 = x * x, x3 = x2 * x;
    return (2 * x3 - 3 * x2 + 1) * p0 + (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) * p1 +
           (x3 - x2) * m1;
  };
  for (double x = 0; x <= 1; x += 0.1) {
    EXPECT_LE(max_abs_diff(path.at(x).rotation, plane(hermite(0, 2, 2, 0.5, x))), 1e-14);
    EXPECT_LE(max_abs_diff(path.at(1 + x).rotation, plane(hermite(2, 1, 0.5, -1, x))), 1e-14);
  }
}

TEST(RotationSplineHalfTurn, SegmentsTurnByTheDocumentedRule) {
  // Keys I, H = diag(−1, −1, 1, 1), H in 4-D: the first segment is a half-turn. The rule makes it
  // +π from e₁ towards e₂, so every scheme turns the (e₁, e₂) plane through positive angles and
  // fixes (e₃, e₄); the Catmull-Rom angle is the Hermite cubic of 0, π, π with tangents π, π/2, 0.
  Eigen::MatrixXd h = Eigen::MatrixXd::Identity(4, 4);
  h(0, 0) = h(1, 1) = -1;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  const std::vector<PoseKey> keys = {
      {0, Pose{Eigen::MatrixXd::Identity(4, 4), zero}}, {1, Pose{h, zero}}, {2, Pose{h, zero}}};
  for (auto method : kSplines) {
    const PosePath path(keys, method);
    for (double t = 0.1; t < 1.0; t += 0.1) {
      const Eigen::MatrixXd r = path.at(t).rotation;
      EXPECT_GT(r(1, 0), 0) << to_string(method) << ": e₁ turns towards +e₂ at t = " << t;
      EXPECT_LE(max_abs_diff(r.bottomRightCorner(2, 2), Eigen::Matrix2d::Identity()), 1e-15);
      EXPECT_LE(std::abs(r(0, 0) - r(1, 1)) + std::abs(r(1, 0) + r(0, 1)), 1e-15)
          << "a plane rotation";
    }
  }
  const PosePath catmull(keys, RotationInterpolation::kCatmullRom);
  for (double x = 0; x <= 1; x += 0.125) {
    const double x2 = x * x, x3 = x2 * x;
    const double phi = (x3 - 2 * x2 + x) * kPi + (-2 * x3 + 3 * x2) * kPi + (x3 - x2) * kPi / 2;
    EXPECT_LE(max_abs_diff(catmull.at(x).rotation.topLeftCorner(2, 2), plane(phi)), 1e-14) << x;
  }
}

}  // namespace
}  // namespace ndr
