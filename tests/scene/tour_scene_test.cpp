// Tours through the scene loader (scenes/README.md, Tours): the plane path's default, its frames
// (the principal angles to each target shrink linearly, no within-plane spin), constant arc
// length at an angular speed across targets, the seamless loop, the errors, and the little tour
// (every axis plane in order) and the local tour (within its angle of the start, and back).
#include <gtest/gtest.h>
#include <ndrender/math/plane_geodesic.h>
#include <ndrender/math/rotation_power.h>
#include <ndrender/scene/tour.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "scene_text.h"

namespace ndr {
namespace {

using test::build_scene_text;
using test::scene_error;

// A grand tour of the 6-D cluster data, orthographic, with the tour's keys as given.
std::string cluster_tour(const std::string& tour, const std::string& animation = "{}") {
  return R"({"dim": 6, "camera": {"projection": "orthographic"}, "animation": )" + animation +
         R"(, "objects": [{"shape": {"type": "points", "file": "data/clusters_6d_0.csv"},
             "tour": {"type": "grand", "seed": 5, )" +
         tour + "}}]}";
}

Eigen::MatrixXd frame_at(const PosePath& p, double t) {
  return projection_frame(p.at(t).rotation, 2);
}

// The arc length of the plane path from t0 to t1: the path is a geodesic between keys, so the sum
// of the geodesic distances (‖principal angles‖) between the ends and the keys in between, each
// piece also cut in `pieces` (a check that the piece is a geodesic), is its arc length, where the
// distance from t0 to t1 would cut the corner at a target.
double arc_length(const PosePath& p, double t0, double t1, int pieces) {
  std::vector<double> cuts{t0};
  for (const PoseKey& k : p.keys())
    if (k.time > t0 && k.time < t1) cuts.push_back(k.time);
  cuts.push_back(t1);
  double s = 0;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    Eigen::MatrixXd previous = frame_at(p, cuts[c]);
    for (int k = 1; k <= pieces; ++k) {
      const Eigen::MatrixXd next = frame_at(p, cuts[c] + (cuts[c + 1] - cuts[c]) * k / pieces);
      s += principal_angles(previous, next).norm();
      previous = next;
    }
  }
  return s;
}

TEST(TourScene, PointsSeenOrthographicallyTakeThePlanePathByDefault) {
  const Scene planes = build_scene_text(cluster_tour(R"("targets": 3, "frames_per_target": 10)"));
  const Scene rotations = build_scene_text(
      cluster_tour(R"("targets": 3, "frames_per_target": 10, "path": "rotations")"));
  const std::vector<Eigen::MatrixXd> targets = grand_tour_targets(6, 3, 5);
  // The rotation path meets every target's pose; the plane path its plane, from the same start.
  EXPECT_EQ(planes.objects[0].motion.at(0).rotation, targets[0]);
  EXPECT_EQ(rotations.objects[0].motion.at(10).rotation, targets[1]);
  for (int m = 1; m < 3; ++m) {
    const Eigen::MatrixXd f = frame_at(planes.objects[0].motion, 10.0 * m);
    EXPECT_LT(principal_angles(f, projection_frame(targets[m], 2)).maxCoeff(), 1e-7) << m;
    EXPECT_GT((planes.objects[0].motion.at(10.0 * m).rotation - targets[m]).norm(), 1e-3);
  }
  // A polytope keeps the rotation path unless asked.
  const Scene cube = build_scene_text(R"({"dim": 5, "camera": {"projection": "orthographic"},
      "objects": [{"shape": "hypercube", "tour": {"type": "grand", "targets": 2,
                   "frames_per_target": 4}}]})");
  EXPECT_EQ(cube.objects[0].motion.at(4).rotation, grand_tour_targets(5, 2, 1)[1]);
}

TEST(TourScene, PlanePathShrinksThePrincipalAnglesLinearlyWithoutSpin) {
  const Scene s = build_scene_text(cluster_tour(R"("targets": 4, "frames_per_target": 12)"));
  const PosePath& p = s.objects[0].motion;
  const std::vector<Eigen::MatrixXd> targets = grand_tour_targets(6, 4, 5);
  for (int m = 0; m + 1 < 4; ++m) {
    const Eigen::MatrixXd target = projection_frame(targets[m + 1], 2);
    const Eigen::VectorXd start = principal_angles(frame_at(p, 12.0 * m), target);
    for (int k = 0; k <= 12; ++k) {
      const double t = 12.0 * m + k;
      // 1e-9: the pose is accumulated through m relative keys, each rounding at 1e-15.
      EXPECT_LT(
          (principal_angles(frame_at(p, t), target) - (1 - k / 12.0) * start).cwiseAbs().maxCoeff(),
          1e-9)
          << "target " << m + 1 << " frame " << t;
      // FᵀF(t + h) symmetric: no spin within the plane (see plane_geodesic_test.cpp).
      const double h = 1e-3;
      const Eigen::MatrixXd q = frame_at(p, t).transpose() * frame_at(p, t + h);
      if (k < 12) EXPECT_LT(0.5 * (q - q.transpose()).cwiseAbs().maxCoeff() / h, 1e-10) << t;
    }
  }
}

TEST(TourScene, AngularSpeedGivesConstantArcLengthAcrossTargets) {
  // 60°/s at 30 fps: 2° of arc per frame, the remainder of each step carried into the next.
  const Scene s = build_scene_text(cluster_tour(R"("targets": 5, "angular_speed": 60)"));
  const PosePath& p = s.objects[0].motion;
  const double per_frame = 2 * std::numbers::pi / 180;
  const std::vector<PoseKey>& keys = p.keys();
  ASSERT_EQ(keys.size(), 5u);
  // The frames run to the last key.
  EXPECT_EQ(s.animation.frame_count, static_cast<int>(std::ceil(keys.back().time)) + 1);
  double lo = 1e9, hi = 0;
  for (int f = 0; f + 1 < static_cast<int>(keys.back().time); ++f) {
    const double a = arc_length(p, f, f + 1, 64);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  // 1 %: the issue's bound; the sub-steps measure arc length, not the chord across a corner.
  EXPECT_LT(hi / lo - 1, 0.01) << lo << " … " << hi;
  EXPECT_NEAR(lo, per_frame, 0.01 * per_frame);
  // Every step's frames follow its length: key m + 1 is ‖τ‖/ω after key m.
  const std::vector<Eigen::MatrixXd> targets = grand_tour_targets(6, 5, 5);
  for (std::size_t m = 0; m + 1 < keys.size(); ++m) {
    const double length =
        principal_angles(frame_at(p, keys[m].time), projection_frame(targets[m + 1], 2)).norm();
    EXPECT_NEAR(keys[m + 1].time - keys[m].time, length / per_frame, 1e-6) << m;
  }
}

TEST(TourScene, RotationPathAtAnAngularSpeedTimesStepsByTheirAngles) {
  const Scene s =
      build_scene_text(cluster_tour(R"("targets": 3, "angular_speed": 30, "path": "rotations")"));
  const std::vector<Eigen::MatrixXd> targets = grand_tour_targets(6, 3, 5);
  const std::vector<PoseKey>& keys = s.objects[0].motion.keys();
  const double per_frame = 1 * std::numbers::pi / 180;
  for (std::size_t m = 0; m + 1 < 3; ++m)
    EXPECT_NEAR(keys[m + 1].time - keys[m].time,
                RotationPower(targets[m + 1] * targets[m].transpose()).angles().norm() / per_frame,
                1e-9);
}

TEST(TourScene, APlaneTourLoopsBackToItsFirstPoseOnAWholeFrame) {
  const Scene s =
      build_scene_text(cluster_tour(R"("targets": 3, "angular_speed": 90)", R"({"loop": true})"));
  const PosePath& p = s.objects[0].motion;
  const double end = p.keys().back().time;
  EXPECT_EQ(end, std::round(end));
  EXPECT_EQ(s.animation.frame_count, static_cast<int>(end));
  EXPECT_LT((p.at(end).rotation - p.at(0).rotation).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TourScene, SpeedAndFramesPerTargetAreOneOrTheOther) {
  EXPECT_NE(
      scene_error(cluster_tour(R"("targets": 3, "angular_speed": 60, "frames_per_target": 9)"))
          .find("both \"angular_speed\" and \"frames_per_target\""),
      std::string::npos);
  EXPECT_NE(scene_error(cluster_tour(R"("targets": 3, "angular_speed": 0)")).find("angular_speed"),
            std::string::npos);
  EXPECT_NE(scene_error(cluster_tour(R"("targets": 3, "path": "lines")")).find("tour path"),
            std::string::npos);
  // The same target twice has no length to move at a speed.
  EXPECT_NE(scene_error(R"({"dim": 4, "objects": [{"shape": "hypercube", "tour": {
      "type": "planned", "angular_speed": 10, "targets": [{}, {}]}}]})")
                .find("same view"),
            std::string::npos);
  EXPECT_NE(scene_error(R"({"dim": 3, "camera": {"projection": "perspective"}, "objects": [
      {"shape": "hypercube", "tour": {"type": "grand", "targets": 2, "path": "planes"}}]})")
                .find("already shows every axis"),
            std::string::npos);
}

// A tour of the golden little tour's 5-D points (tests/golden/little_tour_5d), orthographic.
Scene tour_5d(const std::string& tour) {
  return build_scene_text(R"({"dim": 5, "camera": {"projection": "orthographic"}, "objects": [
      {"shape": {"type": "points", "file": "points.csv"}, "tour": )" +
                              tour + "}]}",
                          "tests/golden/little_tour_5d");
}

TEST(TourScene, LittleTourVisitsEveryPairOfAxisPlanesInOrder) {
  const Scene s = tour_5d(R"({"type": "little", "frames_per_target": 8})");
  const PosePath& p = s.objects[0].motion;
  // (x0, x1), (x0, x2), …, (x0, x4), (x1, x2), …, (x3, x4): the 10 pairs in lexicographic order.
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) pairs.emplace_back(i, j);
  ASSERT_EQ(p.keys().size(), pairs.size());
  EXPECT_EQ(s.animation.frame_count, 9 * 8 + 1);
  for (std::size_t m = 0; m < pairs.size(); ++m) {
    const auto [i, j] = pairs[m];
    SCOPED_TRACE("plane (x" + std::to_string(i) + ", x" + std::to_string(j) + ")");
    Eigen::MatrixXd axes = Eigen::MatrixXd::Zero(5, 2);
    axes(i, 0) = axes(j, 1) = 1;
    EXPECT_EQ(p.keys()[m].time, 8.0 * static_cast<double>(m));
    // 1e-9: the pose is accumulated through m relative keys, each rounding at 1e-15.
    EXPECT_LT(principal_angles(frame_at(p, 8.0 * static_cast<double>(m)), axes).maxCoeff(), 1e-9);
    // Between two axis planes that share an axis the tour turns by 90° in one plane, so half-way
    // it is 45° from both; (x0, x4) → (x1, x2) shares none: 90° in two planes, 45° in each.
    if (m + 1 < pairs.size()) {
      const Eigen::VectorXd half = principal_angles(frame_at(p, 8.0 * m + 4), axes);
      EXPECT_NEAR(half.maxCoeff(), std::numbers::pi / 4, 1e-9);
    }
  }
}

TEST(TourScene, LocalTourStaysWithinItsAngleAndReturns) {
  const double angle = 30 * std::numbers::pi / 180;
  const Scene s = tour_5d(R"({"type": "local", "targets": 7, "seed": 9, "angle": 30,
                              "frames_per_target": 10})");
  const PosePath& p = s.objects[0].motion;
  ASSERT_EQ(p.keys().size(), 7u);
  // The start plane: the first Haar target of the seed, as the grand tour draws it.
  const Eigen::MatrixXd home = projection_frame(grand_tour_targets(5, 1, 9)[0], 2);
  double farthest = 0;
  for (int f = 0; f <= 60; ++f) {
    const double away = principal_angles(frame_at(p, f), home).norm();
    farthest = std::max(farthest, away);
    // 1e-9: rounding of the accumulated relative keys.
    EXPECT_LE(away, angle + 1e-9) << "frame " << f;
    if (f % 20 == 0) EXPECT_LT(away, 1e-9) << "back home at frame " << f;
    if (f % 20 == 10) EXPECT_NEAR(away, angle, 1e-9) << "the far end at frame " << f;
  }
  EXPECT_NEAR(farthest, angle, 1e-9);
  // Each excursion goes another way: the far planes differ.
  EXPECT_GT(principal_angles(frame_at(p, 10), frame_at(p, 30)).maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace ndr
