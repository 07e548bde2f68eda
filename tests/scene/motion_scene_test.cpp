// Motion keys through the scene loader (scenes/README.md: Relative keys, Easing, Spins and loops):
// the issue's 5-cube, the quarter of a full turn against a 90° key, a looping spin without a
// stutter, eased Gaussian keys, and the warnings of scene.warnings.
#include <gtest/gtest.h>
#include <ndrender/math/rotation_power.h>
#include <ndrender/scene/plane_rotation.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/scene/scene_parser.h>
#include <ndrender/scene/tour.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "scene_text.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

Scene build_motion_scene(const std::string& text) { return test::build_scene_text(text); }

double max_abs_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

TEST(MotionScene, FullTurnAsRelativeKeyMovesAndItsQuarterIsANinetyDegreeKey) {
  const Scene turning =
      build_motion_scene(R"({"dim": 5, "objects": [{"shape": "hypercube", "keys": [
      {"frame": 0}, {"frame": 120, "turn": [[0, 4, 360], [1, 3, 360]]}]}]})");
  const Scene ninety = build_motion_scene(R"({"dim": 5, "objects": [{"shape": "hypercube", "keys": [
      {"frame": 0}, {"frame": 30, "rotations": [[0, 4, 90], [1, 3, 90]]}]}]})");
  EXPECT_TRUE(turning.warnings.empty());
  const PosePath& path = turning.objects[0].motion;
  // Every frame differs from the one before (the frames of a spin are never byte-identical).
  for (int f = 1; f < 120; ++f)
    EXPECT_GT(max_abs_diff(path.at(f).rotation, path.at(f - 1).rotation), 1e-3) << f;
  // The issue's bound: the frame at a quarter turn equals the 90° key to 1e-12.
  EXPECT_LT(max_abs_diff(path.at(30).rotation, ninety.objects[0].motion.at(30).rotation), 1e-12);
}

TEST(MotionScene, TheIssuesAbsoluteFullTurnWarns) {
  const Scene s = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "tests/cli/data/motion" /
                             "five_cube_360_rotations.json");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("/objects/0/keys/1/rotations"), std::string::npos);
  EXPECT_NE(s.warnings[0].find("\"turn\": [[0, 4, 360], [1, 3, 360]]"), std::string::npos);
  // And it is right: the object does not move.
  EXPECT_LT(max_abs_diff(s.objects[0].motion.at(60).rotation, Eigen::MatrixXd::Identity(5, 5)),
            1e-12);
}

TEST(MotionScene, HalfTurnsAndSmallStepsDoNotWarn) {
  EXPECT_TRUE(build_motion_scene(R"({"dim": 4, "objects": [{"shape": "hypercube", "keys": [
      {"frame": 0, "rotations": [[0, 1, 10]]}, {"frame": 9, "rotations": [[1, 0, 170]]},
      {"frame": 19, "rotations": [[0, 1, 10], [2, 3, 180]]}]}]})")
                  .warnings.empty());
  // 180.5° is past a half-turn: warned (the geodesic goes the other way round).
  EXPECT_EQ(build_motion_scene(R"({"dim": 4, "objects": [{"shape": "hypercube", "keys": [
      {"frame": 0}, {"frame": 9, "rotations": [[0, 1, 180.5]]}]}]})")
                .warnings.size(),
            1u);
}

TEST(MotionScene, LoopingSpinHasNoStutter) {
  // One turn over 48 frames, looping: frame 48 ≡ frame 0, and the step from the last frame to the
  // first equals every other step (the issue's stutter test).
  const Scene s = build_motion_scene(R"({"dim": 4, "animation": {"frames": 48, "loop": true},
      "objects": [{"shape": "hypercube", "spin": [[0, 3, 1], [1, 2, 2]]}]})");
  ASSERT_TRUE(s.animation.loop);
  const PosePath& p = s.objects[0].motion;
  const int n = s.animation.frame_count;
  const auto step = [&](int from, int to) {
    return Eigen::MatrixXd(p.at(to).rotation * p.at(from).rotation.transpose());
  };
  const Eigen::MatrixXd ordinary = step(0, 1);
  EXPECT_GT(max_abs_diff(ordinary, Eigen::MatrixXd::Identity(4, 4)), 0.1);
  // Rounding of angles up to 4π: a few ulps.
  EXPECT_LT(max_abs_diff(step(n - 1, 0), ordinary), 1e-12);
  EXPECT_LT(max_abs_diff(step(17, 18), ordinary), 1e-12);
  EXPECT_LT(max_abs_diff(p.at(n).rotation, p.at(0).rotation), 1e-12);
  // Without loop, the spin completes at the last frame instead: frame N − 1 ≡ frame 0, a repeat.
  const Scene once = build_motion_scene(R"({"dim": 4, "animation": {"frames": 48},
      "objects": [{"shape": "hypercube", "spin": [[0, 3, 1]]}]})");
  EXPECT_LT(max_abs_diff(once.objects[0].motion.at(47).rotation, Eigen::MatrixXd::Identity(4, 4)),
            1e-12);
}

TEST(MotionScene, LoopWithoutFramesEndsBeforeTheLastKey) {
  const Scene s = build_motion_scene(R"({"dim": 5, "animation": {"loop": true}, "objects": [
      {"shape": "hypercube", "keys": [{"frame": 0}, {"frame": 120, "turn": [[0, 4, 360]]}]}]})");
  EXPECT_EQ(s.animation.frame_count, 120);
  const Scene committed = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/spin_5cube.json");
  EXPECT_EQ(committed.animation.frame_count, 120);
  const PosePath& p = committed.objects[0].motion;
  const Eigen::MatrixXd ordinary = p.at(1).rotation * p.at(0).rotation.transpose();
  EXPECT_LT(max_abs_diff(p.at(0).rotation * p.at(119).rotation.transpose(), ordinary), 1e-12);
}

TEST(MotionScene, EaseAppliesToPoseAndGaussianKeysWithKeyOverrides) {
  const Scene s = build_motion_scene(R"({"dim": 3, "objects": [
      {"shape": "hypercube", "ease": "smooth", "keys": [
        {"frame": 0}, {"frame": 10, "rotations": [[0, 1, 90]], "translation": [1, 0, 0]},
        {"frame": 20, "rotations": [[0, 1, 180]], "ease": "linear"}]},
      {"shape": {"type": "gaussian", "keys": [
        {"frame": 0, "mean": [0, 0, 0], "cov": [1, 1, 1]},
        {"frame": 10, "mean": [4, 0, 0], "cov": [1, 1, 1], "ease": [0.333333333333333333, 0,
                                                                   0.666666666666666667, 1]}]}}]})");
  const PosePath& p = s.objects[0].motion;
  const double x = 6 * std::pow(0.3, 5) - 15 * std::pow(0.3, 4) + 10 * std::pow(0.3, 3);
  EXPECT_LT(max_abs_diff(p.at(3).rotation, compose_plane_rotations(3, {{0, 1, 90 * x}})), 1e-12);
  EXPECT_NEAR(p.at(3).translation(0), x, 1e-12);
  // The second segment's own "linear".
  EXPECT_LT(max_abs_diff(p.at(13).rotation, compose_plane_rotations(3, {{0, 1, 117}})), 1e-12);
  // The Gaussian's mean follows 3x² − 2x³ (the Bézier with thirds and y = 0, 1).
  const double y = 3 * 0.09 - 2 * 0.027;
  EXPECT_NEAR(s.objects[1].gaussian->at(3).mean(0), 4 * y, 1e-9);
}

TEST(MotionScene, CameraTakesEaseAndSpin) {
  const Scene s = build_motion_scene(R"({"dim": 4, "animation": {"frames": 11},
      "camera": {"spin": [[0, 1, 0.25]], "ease": "ease-in", "keys": [
        {"frame": 0}, {"frame": 10, "translation": [0, 0, 0, 1]}]},
      "objects": [{"shape": "hypercube"}]})");
  EXPECT_LT(max_abs_diff(s.camera.motion.at(10).rotation, compose_plane_rotations(4, {{0, 1, 90}})),
            1e-12);
  EXPECT_LT(s.camera.motion.at(3).translation(3), 0.3);  // ease-in starts slowly
}

TEST(MotionScene, GrandTourVisitsItsSeedsHaarTargetsAndLoopsBack) {
  const Scene s = build_motion_scene(R"({"dim": 6, "animation": {"loop": true}, "objects": [
      {"shape": "cross-polytope", "tour": {"type": "grand", "targets": 4, "seed": 11,
                                           "frames_per_target": 10}}]})");
  EXPECT_EQ(s.animation.frame_count, 40);  // 4 targets × 10 frames, frame 40 ≡ frame 0
  const std::vector<Eigen::MatrixXd> targets = grand_tour_targets(6, 4, 11);
  const PosePath& p = s.objects[0].motion;
  for (int m = 0; m < 4; ++m) EXPECT_EQ(p.at(10 * m).rotation, targets[m]) << m;
  EXPECT_EQ(p.at(40).rotation, targets[0]);
  // Between targets: the paper's geodesic.
  const Eigen::MatrixXd half =
      RotationPower(targets[2] * targets[1].transpose()).power(0.5) * targets[1];
  EXPECT_LT(max_abs_diff(p.at(15).rotation, half), 1e-12);
  // Another seed, other targets.
  EXPECT_GT(max_abs_diff(grand_tour_targets(6, 1, 12)[0], targets[0]), 0.1);
}

TEST(MotionScene, GrandTourOfTheSameSeedIsPinned) {
  // The same seed gives the same targets on every machine: entries of seed 7's first 6-D target
  // (the scene tour_6d_clusters.json) from a separate pure-Python computation (the same stream,
  // then Gram-Schmidt, which gives the positive-diagonal QR directly, and the det fix), to 1e-12:
  // the C library's log, cos and sin may differ in the last ulp between platforms.
  const Eigen::MatrixXd q = grand_tour_targets(6, 1, 7)[0];
  const Scene again = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/tour_6d_clusters.json");
  EXPECT_EQ(again.objects[0].motion.at(0).rotation, q);
  EXPECT_EQ(again.objects[3].motion.at(100).rotation, again.objects[0].motion.at(100).rotation);
  const double expected[3][2] = {{-0.07095792687534623, 0.252094578936332},
                                 {0.3885116463175563, -0.10213329196460083},
                                 {0.4831256244002244, 0.10621358104129133}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(q(i, j), expected[i][j], 1e-12) << i << ", " << j;
}

TEST(MotionScene, PlannedTourTakesTheListedTargets) {
  const Scene s = build_motion_scene(R"({"dim": 4, "objects": [{"shape": "hypercube", "tour": {
      "type": "planned", "frames_per_target": 5,
      "targets": [{}, {"rotations": [[0, 3, 90]]}, {"rotations": [[1, 2, 60]]}]}}]})");
  EXPECT_EQ(s.animation.frame_count, 11);  // keys at 0, 5, 10
  const PosePath& p = s.objects[0].motion;
  EXPECT_LT(max_abs_diff(p.at(5).rotation, compose_plane_rotations(4, {{0, 3, 90}})), 1e-12);
  EXPECT_LT(max_abs_diff(p.at(2.5).rotation, compose_plane_rotations(4, {{0, 3, 45}})), 1e-12);
  EXPECT_LT(max_abs_diff(p.at(10).rotation, compose_plane_rotations(4, {{1, 2, 60}})), 1e-12);
}

// The memory of motion (math/pose_path.h) is bounded before the keys are made, and counted by
// the estimate: a spline's turn of 10⁸° (1.1 M steps of 90°) and a 64-D grand tour of 100 000
// targets are refused in well under a second; a small spline turn is counted in `once`.
std::string build_error(const std::string& text) {
  try {
    build_motion_scene(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionMemory, AHugeSplineTurnIsRefusedBeforeItsStepsAreMade) {
  const auto start = std::chrono::steady_clock::now();
  const std::string e = build_error(R"({"dim": 4, "objects": [{"shape": "hypercube",
      "interpolation": "catmull-rom",
      "keys": [{"frame": 0}, {"frame": 10, "turn": [[0, 1, 1e8]]}, {"frame": 20}]}]})");
  EXPECT_NE(e.find("the catmull-rom spline cuts each turn into steps of 90°"), std::string::npos)
      << e;
  EXPECT_NE(e.find("the limit is 512 MiB a path"), std::string::npos) << e;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  // The geodesic follows the same turn in closed form: one segment, accepted.
  EXPECT_EQ(build_error(R"({"dim": 4, "objects": [{"shape": "hypercube",
      "keys": [{"frame": 0}, {"frame": 10, "turn": [[0, 1, 1e8]]}, {"frame": 20}]}]})"),
            "");
}

TEST(MotionMemory, AHugeGrandTourIsRefusedBeforeItsTargetsAreDrawn) {
  const auto start = std::chrono::steady_clock::now();
  const std::string e = build_error(R"({"dim": 64, "animation": {"frames": 10},
      "objects": [{"shape": "cross-polytope",
      "tour": {"type": "grand", "targets": 100000, "frames_per_target": 1}}]})");
  EXPECT_NE(e.find("this tour makes 100 001 keys of 64×64 rotations"), std::string::npos) << e;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(MotionMemory, TheEstimateCountsTheMotion) {
  // 4-D, a Catmull-Rom spline through a turn of 9 000° (100 steps) besides two keys.
  const Scene s = build_motion_scene(R"({"dim": 4, "objects": [{"shape": "hypercube",
      "interpolation": "catmull-rom",
      "keys": [{"frame": 0}, {"frame": 10, "turn": [[0, 1, 9000]]}, {"frame": 20}]}]})");
  const double motion = estimate_cost(s).memory.motion;
  EXPECT_EQ(motion, s.objects[0].motion.memory_bytes() + s.camera.motion.memory_bytes());
  EXPECT_EQ(s.objects[0].motion.memory_bytes(),
            pose_path_bytes(4, 102, RotationInterpolation::kCatmullRom));
  EXPECT_GE(estimate_cost(s).bytes, motion);
}

}  // namespace
}  // namespace ndr
