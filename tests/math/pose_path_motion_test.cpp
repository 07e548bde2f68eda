// Tests of PosePath beyond the paper's eq. 13: relative turn keys (accumulated poses, several full
// turns, splines through them), easing of the segment parameter, and spins.
#include <gtest/gtest.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/scene/plane_rotation.h>

#include <numbers>

#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::max_abs_diff;

using rotation_testing::kPi;

PoseKey absolute(double t, const Eigen::MatrixXd& r, int n) {
  return {t, Pose{r, Eigen::VectorXd::Zero(n)}};
}
PoseKey turn(double t, int n, const std::vector<TurnPlane>& planes, Easing ease = {}) {
  return {t, Pose{Eigen::MatrixXd(), Eigen::VectorXd::Zero(n)}, RelativeTurn(n, planes), ease};
}
double radians(double degrees) { return degrees * kPi / 180; }

TEST(PosePathTurn, FullTurnsInTwoPlanesTurnAndComeBackToTheStart) {
  // The 5-cube keyed [[0, 4, 360], [1, 3, 360]] over frames 0 … 119: as a relative key it turns.
  const int n = 5;
  const PosePath path({absolute(0, Eigen::MatrixXd::Identity(n, n), n),
                       turn(119, n, {{0, 4, radians(360)}, {1, 3, radians(360)}})});
  for (const double t : {0.0, 10.0, 29.75, 60.0, 119.0}) {
    const double degrees = 360 * t / 119;
    const Eigen::MatrixXd expected = compose_plane_rotations(n, {{0, 4, degrees}, {1, 3, degrees}});
    // Angles up to 2π: cos/sin to a few ulps.
    EXPECT_LT(max_abs_diff(path.at(t).rotation, expected), 1e-12) << t;
  }
  // Frames differ; the end pose is the start pose.
  EXPECT_GT(max_abs_diff(path.at(30).rotation, path.at(0).rotation), 0.5);
  EXPECT_LT(max_abs_diff(path.keys()[1].pose.rotation, Eigen::MatrixXd::Identity(n, n)), 1e-12);
}

TEST(PosePathTurn, QuarterOfAThreeSixtyTurnEqualsANinetyDegreeKey) {
  const int n = 4;
  const PosePath full(
      {absolute(0, Eigen::MatrixXd::Identity(n, n), n), turn(100, n, {{0, 3, radians(360)}})});
  const PosePath ninety({absolute(0, Eigen::MatrixXd::Identity(n, n), n),
                         absolute(25, compose_plane_rotations(n, {{0, 3, 90}}), n)});
  // The frame at x = 1/4 equals R(90°) to 1e-12: cos/sin of a quarter of 2π to a few ulps.
  EXPECT_LT(max_abs_diff(full.at(25).rotation, ninety.at(25).rotation), 1e-12);
  EXPECT_LT(max_abs_diff(full.at(25).rotation, compose_plane_rotations(n, {{0, 3, 90}})), 1e-12);
}

TEST(PosePathTurn, TurnsAccumulateFromThePoseBefore) {
  // R_b = exp(L)·R_a: a relative key after an absolute one starts from it, and an absolute key
  // after a relative one is reached by the geodesic from the accumulated pose.
  const int n = 4;
  const Eigen::MatrixXd start = compose_plane_rotations(n, {{1, 2, 30}});
  const PosePath path({absolute(0, start, n), turn(10, n, {{0, 1, radians(720)}}),
                       turn(20, n, {{2, 3, radians(-450)}}),
                       absolute(30, Eigen::MatrixXd::Identity(n, n), n)});
  const Eigen::MatrixXd r10 = start;  // two full turns
  const Eigen::MatrixXd r20 = compose_plane_rotations(n, {{2, 3, -450}}) * r10;
  EXPECT_LT(max_abs_diff(path.at(10).rotation, r10), 1e-12);
  EXPECT_LT(max_abs_diff(path.at(20).rotation, r20), 1e-12);
  EXPECT_LT(max_abs_diff(path.at(15).rotation, compose_plane_rotations(n, {{2, 3, -225}}) * r10),
            1e-12);
  EXPECT_LT(max_abs_diff(path.at(5).rotation, compose_plane_rotations(n, {{0, 1, 360}}) * start),
            1e-12);
  // 25: halfway along the geodesic from R_20 to I.
  const Eigen::MatrixXd half = RotationPower(r20.transpose()).power(0.5) * r20;
  EXPECT_LT(max_abs_diff(path.at(25).rotation, half), 1e-12);
}

TEST(PosePathTurn, FirstKeyCannotBeRelative) {
  EXPECT_THROW(PosePath({turn(0, 3, {{0, 1, 1.0}}), turn(1, 3, {{0, 1, 1.0}})}), InputError);
}

TEST(PosePathTurn, SplinesFollowTheTurnsThroughTheAccumulatedPoses) {
  // A Catmull-Rom spline through keys whose middle segment turns 720°: the turn is cut into
  // steps of at most 90°, so at the middle of the segment the pose has turned about 360°, not the
  // principal geodesic's 0°; the keys are still hit exactly.
  const int n = 3;
  for (const auto method : {RotationInterpolation::kCatmullRom, RotationInterpolation::kBSpline}) {
    const PosePath path({absolute(0, Eigen::MatrixXd::Identity(n, n), n),
                         turn(10, n, {{0, 1, radians(720)}}), turn(20, n, {{0, 1, radians(90)}})},
                        method);
    // The 720° turn is cut into 8 steps of 90°, 1.25 frames each. At t = 1.25 and 3.75 (cut
    // points) the pose is 90° and 270° for the interpolating spline; the B-spline approximates,
    // within a few degrees on a constant-speed stretch.
    const double tolerance = method == RotationInterpolation::kCatmullRom ? 1e-9 : 0.05;
    EXPECT_LT(max_abs_diff(path.at(1.25).rotation, compose_plane_rotations(n, {{0, 1, 90}})),
              tolerance)
        << to_string(method);
    EXPECT_LT(max_abs_diff(path.at(3.75).rotation, compose_plane_rotations(n, {{0, 1, 270}})),
              tolerance)
        << to_string(method);
    EXPECT_LT(max_abs_diff(path.at(20).rotation, compose_plane_rotations(n, {{0, 1, 90}})), 1e-12);
  }
}

TEST(PosePathEase, EasingRemapsTheSegmentParameter) {
  // R(t) = R_{a→b}(ease(x)·θ)·R_a and the translation (1 − x')p_a + x'p_b.
  const int n = 3;
  const Easing ease = *Easing::from_name("ease-in-out");
  PoseKey b = absolute(10, compose_plane_rotations(n, {{0, 2, 120}}), n);
  b.pose.translation = Eigen::Vector3d(2, 0, -4);
  b.ease = ease;
  const PosePath path({absolute(0, Eigen::MatrixXd::Identity(n, n), n), b});
  for (const double t : {1.0, 3.0, 5.0, 9.0}) {
    const double x = ease(t / 10);
    EXPECT_LT(max_abs_diff(path.at(t).rotation, compose_plane_rotations(n, {{0, 2, 120 * x}})),
              1e-12);
    EXPECT_LT((path.at(t).translation - x * b.pose.translation).norm(), 1e-12);
  }
  // And a relative key with easing.
  const PosePath turning({absolute(0, Eigen::MatrixXd::Identity(n, n), n),
                          turn(10, n, {{0, 1, radians(540)}}, Easing::smooth())});
  const double x = Easing::smooth()(0.3);
  EXPECT_LT(max_abs_diff(turning.at(3).rotation, compose_plane_rotations(n, {{0, 1, 540 * x}})),
            1e-12);
}

TEST(PosePathSpin, SpinComposesWithTheKeysInTheWorldFrame) {
  // exp((t / period)·S)·R_keys(t): a spin of 2 turns in plane (0, 1) over a period of 40 on top of
  // a keyed 90° turn in plane (2, 3).
  const int n = 4;
  PosePath path({absolute(0, Eigen::MatrixXd::Identity(n, n), n),
                 absolute(20, compose_plane_rotations(n, {{2, 3, 90}}), n)});
  path.set_spin({RelativeTurn(n, {{0, 1, 2 * 2 * kPi}}), 40});
  for (const double t : {0.0, 5.0, 10.0, 30.0, 40.0}) {
    const Eigen::MatrixXd keyed = compose_plane_rotations(n, {{2, 3, 90 * std::min(t, 20.0) / 20}});
    const Eigen::MatrixXd spun = compose_plane_rotations(n, {{0, 1, 720 * t / 40}});
    EXPECT_LT(max_abs_diff(path.at(t).rotation, spun * keyed), 1e-12) << t;
  }
}

}  // namespace
}  // namespace ndr
