// load_scene on good scenes: every committed scene loads, defaults are the documented ones, and
// the keys become the poses, colours and shapes they describe.
#include <gtest/gtest.h>
#include <ndrender/core/srgb.h>
#include <ndrender/scene/plane_rotation.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/scene/scene_parser.h>

#include <cmath>
#include <filesystem>

#include "scene_text.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

Scene build(const std::string& text) { return test::build_scene_text(text); }

std::string error_of(const std::string& text) { return test::scene_error(text); }

TEST(SceneLoader, EveryCommittedSceneLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(NDRENDER_SOURCE_DIR) / "scenes")) {
    const fs::path& p = entry.path();
    if (p.extension() != ".json" || p.filename().string().ends_with(".schema.json")) continue;
    SCOPED_TRACE(p.string());
    const Scene s = load_scene(p);
    EXPECT_EQ(s.name, p.stem().string());
    EXPECT_GE(s.animation.frame_count, 1);
    EXPECT_FALSE(s.objects.empty());
    EXPECT_EQ(s.camera.steps.size(), static_cast<std::size_t>(s.dim - 2));
    for (const SceneObject& o : s.objects) {
      EXPECT_EQ(o.mesh.vertices.rows(), s.dim);
      EXPECT_GT(o.mesh.vertices.cols(), 0);
      EXPECT_EQ(o.motion.at(0, s.dim).rotation.rows(), s.dim);
    }
    ++count;
  }
  EXPECT_GE(count, 15);
}

TEST(SceneLoader, TheReadmeMinimalSceneGetsTheDocumentedDefaults) {
  const Scene s = build(R"({
    "dim": 4,
    "objects": [
      { "shape": "hypercube",
        "keys": [ { "frame": 0 }, { "frame": 59, "rotations": [[0, 3, 90]] } ] }
    ]
  })");
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.dim, 4);
  EXPECT_EQ(s.animation.frame_count, 60);  // runs to the last key
  EXPECT_EQ(s.animation.fps, 30.0);
  EXPECT_EQ(s.image.width, 1280);
  EXPECT_EQ(s.image.height, 720);
  EXPECT_EQ(s.image.antialias, 2);
  EXPECT_EQ(s.camera.kind, ProjectionKind::kPerspective);
  ASSERT_EQ(s.camera.steps.size(), 2u);
  EXPECT_EQ(s.camera.steps[0].focal_length, 1.0);
  EXPECT_EQ(s.camera.steps[1].eye_distance, 3.0);
  EXPECT_FALSE(s.camera.scale.has_value());
  EXPECT_EQ(s.camera.margin, 0.08);
  ASSERT_EQ(s.objects.size(), 1u);
  const SceneObject& o = s.objects[0];
  EXPECT_EQ(o.name, "hypercube");
  EXPECT_EQ(o.mesh.vertices.cols(), 16);
  EXPECT_EQ(o.mesh.edges.size(), 32u);
  EXPECT_EQ(o.style.depth_cue, DepthCue::kFade);
  EXPECT_EQ(o.motion.method(), RotationInterpolation::kGeodesic);
  ASSERT_EQ(o.motion.keys().size(), 2u);
  EXPECT_EQ(o.motion.keys()[0].pose.rotation, Eigen::MatrixXd::Identity(4, 4));
  EXPECT_EQ(o.motion.keys()[1].pose.rotation, plane_rotation_matrix(4, {0, 3, 90}));
  EXPECT_EQ(o.motion.keys()[1].pose.translation, Eigen::VectorXd::Zero(4));
  EXPECT_FALSE(o.gaussian.has_value());
}

TEST(SceneLoader, WithoutKeysTheAnimationHasOneFrameAndTheObjectStandsStill) {
  const Scene s = build(R"({"dim": 3, "objects": [{"shape": "simplex"}]})");
  EXPECT_EQ(s.animation.frame_count, 1);
  EXPECT_EQ(s.objects[0].motion.at(10).rotation, Eigen::MatrixXd::Identity(3, 3));
}

TEST(SceneLoader, KeysBecomePosesComposedInOrder) {
  const Scene s = build(R"({"dim": 5, "animation": {"frames": 10},
    "objects": [{"shape": "cross-polytope", "interpolation": "geodesic",
      "keys": [{"frame": 2, "rotations": [[0, 4, 30], [1, 2, -45.5]], "translation": [1, 2, 3, 4, 5]}]}]})");
  const PoseKey& k = s.objects[0].motion.keys()[0];
  EXPECT_EQ(k.time, 2.0);
  EXPECT_EQ(k.pose.rotation, compose_plane_rotations(5, {{0, 4, 30}, {1, 2, -45.5}}));
  EXPECT_EQ(k.pose.translation, (Eigen::VectorXd(5) << 1, 2, 3, 4, 5).finished());
  EXPECT_EQ(s.animation.frame_count, 10);  // "frames" wins over the last key
}

TEST(SceneLoader, HandTypedMatricesAreSnappedToTheNearestRotation) {
  // cos 45° to 7 digits: orthogonal to about 1e-7, inside the 1e-6·n the loader accepts.
  const Scene s = build(R"({"dim": 2, "objects": [{"shape": "hypercube",
    "keys": [{"frame": 0, "matrix": [[0.7071068, -0.7071068], [0.7071068, 0.7071068]]}]}]})");
  const Eigen::MatrixXd& r = s.objects[0].motion.keys()[0].pose.rotation;
  // After snapping, orthogonal to rounding (1e-15) and within 1e-7 of the typed entries.
  EXPECT_LT((r.transpose() * r - Eigen::MatrixXd::Identity(2, 2)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(r(0, 0), std::sqrt(0.5), 1e-7);
}

TEST(SceneLoader, ColoursAreSrgbConvertedToLinearLight) {
  const Scene s = build(R"({"dim": 2, "image": {"background": "#808080", "background_alpha": 0},
    "objects": [{"shape": "hypercube", "style": {"edge_color": [1, 0.5, 0], "depth_cue": "hue",
      "depth_color": "#FF0000", "opacity": 0.25, "edge_width": 3, "vertex_radius": 0, "depth_cue_strength": 1}}]})");
  EXPECT_FLOAT_EQ(s.image.background.r, srgb_decode(128 / 255.0));
  EXPECT_EQ(s.image.background_alpha, 0.0f);
  const ObjectStyle& st = s.objects[0].style;
  EXPECT_EQ(st.edge_color.r, 1.0f);
  EXPECT_FLOAT_EQ(st.edge_color.g, srgb_decode(0.5));
  EXPECT_EQ(st.edge_color.b, 0.0f);
  EXPECT_EQ(st.depth_color.r, 1.0f);
  EXPECT_EQ(st.depth_cue, DepthCue::kHue);
  EXPECT_EQ(st.opacity, 0.25f);
  EXPECT_EQ(st.edge_width_px, 3.0f);
  EXPECT_EQ(st.vertex_radius_px, 0.0f);
}

TEST(SceneLoader, CameraTakesPerStepListsOrthographicAndFixedScale) {
  const Scene s =
      build(R"({"dim": 5, "camera": {"projection": "orthographic", "focal_length": [1, 2, 3],
    "eye_distance": 4, "scale": 120, "margin": 0,
    "keys": [{"frame": 0}, {"frame": 30, "rotations": [[0, 4, 90]]}], "interpolation": "geodesic"},
    "objects": [{"shape": "simplex"}]})");
  EXPECT_EQ(s.camera.kind, ProjectionKind::kOrthographic);
  ASSERT_EQ(s.camera.steps.size(), 3u);
  EXPECT_EQ(s.camera.steps[2].focal_length, 3.0);
  EXPECT_EQ(s.camera.steps[2].eye_distance, 4.0);
  EXPECT_EQ(s.camera.scale, 120.0);
  EXPECT_EQ(s.camera.margin, 0.0);
  EXPECT_EQ(s.camera.motion.keys().size(), 2u);
  EXPECT_EQ(s.animation.frame_count, 31);  // camera keys count for the default too
  EXPECT_FALSE(build(R"({"dim": 3, "camera": {"scale": "fit"}, "objects": [{"shape": "simplex"}]})")
                   .camera.scale);
}

TEST(SceneLoader, TrailsAndShapesFromFiles) {
  const Scene s = build(R"({"dim": 4, "objects": [
    {"shape": {"type": "off", "file": "data/duoprism_5_6.off", "scale": 2},
     "trails": [{"vertices": [0, 29], "color": "#ffffff", "dot_radius": 3, "every": 2, "length": 10}]},
    {"name": "torus", "shape": {"type": "points", "file": "data/clifford_torus.csv"}},
    {"shape": {"type": "mesh", "vertices": [[0, 0, 0, 0], [1, 0, 0, 0]], "edges": [[0, 1]]}}]})");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].name, "duoprism_5_6 0");
  EXPECT_EQ(s.objects[0].mesh.edges.size(), 60u);
  EXPECT_NEAR(s.objects[0].mesh.vertices.col(0).norm(), 2 * std::sqrt(2.0), 1e-12);  // scaled ×2
  const Trail& t = s.objects[0].trails[0];
  EXPECT_EQ(t.vertices, (std::vector<std::uint32_t>{0, 29}));
  EXPECT_EQ(t.color.g, 1.0f);
  EXPECT_EQ(t.dot_radius_px, 3.0f);
  EXPECT_EQ(t.every, 2);
  EXPECT_EQ(t.length, 10);
  EXPECT_EQ(s.objects[1].name, "torus");
  EXPECT_EQ(s.objects[1].mesh.vertices.cols(), 1200);
  EXPECT_TRUE(s.objects[1].mesh.edges.empty());
  EXPECT_EQ(s.objects[2].mesh.edges.size(), 1u);
}

TEST(SceneLoader, GaussianObjectsCarryTheirPathAndTemplate) {
  const Scene s = build(R"({"dim": 3, "objects": [{"shape": {"type": "gaussian", "method": "linear",
    "sigma": 2, "segments": 8, "keys": [
      {"frame": 0, "mean": [0, 0, 0], "cov": [1, 2, 3]},
      {"frame": 20, "mean": [1, 0, 0], "cov": [[2, 0.5, 0], [0.5, 1, 0], [0, 0, 1]]}]}}]})");
  const SceneObject& o = s.objects[0];
  ASSERT_TRUE(o.gaussian.has_value());
  EXPECT_EQ(o.gaussian->keys().size(), 2u);
  EXPECT_EQ(o.gaussian->keys()[0].gaussian.cov,
            Eigen::Vector3d(1, 2, 3).asDiagonal().toDenseMatrix());
  EXPECT_EQ(o.gaussian_scale, 2.0);
  EXPECT_EQ(o.mesh.vertices.cols(), 6 + 3 * 4);  // 2n + C(n,2)·(segments − 4)
  EXPECT_EQ(s.animation.frame_count, 21);
  // The linear method at the midpoint is the entrywise mean (eq. 20); 1e-12 is rounding.
  EXPECT_NEAR(o.gaussian->at(10).cov(0, 1), 0.25, 1e-12);
}

TEST(SceneLoader, ErrorsNameTheirValue) {
  // A few messages in full (the corpus in tests/scene/bad covers the rest).
  EXPECT_EQ(
      error_of("{\n\"dim\": 4,\n\"objects\": [{\"shape\": \"hypercube\", \"style\": {\"opacity\": "
               "-1}}]}"),
      "test.json:3:57: /objects/0/style/opacity: \"opacity\" is -1; expected an opacity 0 … 1");
  EXPECT_EQ(error_of("[1, 2]"),
            "test.json:1:1: the scene is an array of 2; expected an object {\"dim\": …, "
            "\"objects\": […]}");
  EXPECT_EQ(
      error_of(
          "{\"dim\": 4, \"objects\": [{\"shape\": \"hypercube\", \"interpolation\": \"slerp\"}]}"),
      "test.json:1:64: /objects/0/interpolation: unknown interpolation \"slerp\"; expected one of "
      "geodesic, catmull-rom, bspline");
}

}  // namespace
}  // namespace ndr
