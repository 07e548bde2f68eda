// The render memory model (scene_limits.h): trail dots and paths, framebuffers × frames in flight,
// and the refusal when one frame does not fit.
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/scene/object_faces.h>
#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_limits.h>

#include <string>

namespace ndr {
namespace {

// A scene of `objects` objects of `vertices` vertices each (no edges), with `trails` trails of
// every vertex per object.
Scene trail_scene(int objects, int vertices, int trails, int frames, int length = 0) {
  Scene s;
  s.source_path = "trails.json";
  s.dim = 4;
  s.image.width = 64;
  s.image.height = 48;
  s.animation.frame_count = frames;
  for (int o = 0; o < objects; ++o) {
    SceneObject obj;
    obj.mesh.vertices = Eigen::MatrixXd::Zero(4, vertices);
    for (int t = 0; t < trails; ++t) {
      Trail trail;
      for (int v = 0; v < vertices; ++v) trail.vertices.push_back(static_cast<std::uint32_t>(v));
      trail.length = length;
      obj.trails.push_back(trail);
    }
    s.objects.push_back(obj);
  }
  return s;
}

std::string refusal(const Scene& s, bool depth = false) {
  try {
    frames_in_flight_that_fit(s, depth);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A 10-cube's 1 024 vertices trailed over 100 000 frames: a late frame draws 102 400 000 dots
// (without the model it took 48 s and 3.5 GB before bad_alloc).
TEST(SceneLimits, RefusesTrailsWhoseLateFramesDrawTooManyDots) {
  Scene s = trail_scene(1, 1024, 1, 100'000);
  s.dim = 10;
  s.objects[0].mesh.vertices = Eigen::MatrixXd::Zero(10, 1024);
  const SceneCost cost = estimate_cost(s);
  EXPECT_EQ(cost.trail_dots, 1024.0 * 100'000);
  EXPECT_EQ(cost.memory.trail_dots, kTrailDotBytes * 1024 * 100'000);
  EXPECT_GT(cost.bytes, kMaxSceneBytes);
  const std::string message = refusal(s);
  EXPECT_NE(message.find("trails.json: too large to render"), std::string::npos) << message;
  EXPECT_NE(message.find("102 400 000 a frame"), std::string::npos) << message;
  EXPECT_NE(message.find("over the limit of 2.0 GiB"), std::string::npos) << message;
  EXPECT_NE(message.find("trail vertices"), std::string::npos) << message;  // the advice
}

// The rule on other inputs: two objects with eight trails each; the dots of all of them count,
// per frame, and a trail's length bounds its reach.
TEST(SceneLimits, CountsEveryTrailOfEveryObject) {
  // 2 objects × 8 trails × 64 vertices × 20 000 frames = 20 480 000 dots: 1.07 GiB of dots and
  // 0.61 GiB of paths, so one frame fits and two do not.
  const Scene fits_one = trail_scene(2, 64, 8, 20'000);
  EXPECT_EQ(estimate_cost(fits_one).trail_dots, 2.0 * 8 * 64 * 20'000);
  EXPECT_EQ(estimate_cost(fits_one).trail_path_points, 2.0 * 8 * 64 * 20'000);
  EXPECT_EQ(frames_in_flight_that_fit(fits_one, false), 1);
  // Twice the frames: refused.
  EXPECT_NE(refusal(trail_scene(2, 64, 8, 40'000)), "");
  // The same trails reaching back 99 frames: 100 dots a vertex per frame, so many frames fit
  // (what is left is the paths, traced once).
  const Scene short_trails = trail_scene(2, 64, 8, 40'000, 99);
  EXPECT_EQ(estimate_cost(short_trails).trail_dots, 2.0 * 8 * 64 * 100);
  EXPECT_GT(frames_in_flight_that_fit(short_trails, false), 100);
  // `every` thins both the dots and the paths.
  Scene thinned = trail_scene(2, 64, 8, 40'000);
  for (SceneObject& o : thinned.objects)
    for (Trail& t : o.trails) t.every = 4;
  EXPECT_EQ(estimate_cost(thinned).trail_dots, 2.0 * 8 * 64 * 10'000);
  EXPECT_EQ(frames_in_flight_that_fit(thinned, false), 3);
}

// Framebuffers × frames in flight: 16 bytes a pixel (20 with the EXR depth plane) for each frame
// drawn at once. 4096×4095 × 8 frames is just under 2 GiB; 4096×4096 × 8 is just over.
TEST(SceneLimits, FramesInFlightFitTheFramebuffers) {
  Scene s = trail_scene(1, 1, 0, 8);
  s.image.width = 4096;
  s.image.height = 4095;
  EXPECT_EQ(frames_in_flight_that_fit(s, false), 8);
  s.image.height = 4096;
  EXPECT_EQ(frames_in_flight_that_fit(s, false), 7);
  EXPECT_EQ(frames_in_flight_that_fit(s, true), 6);  // 320 MiB each
  // 8192² (1 GiB a framebuffer) with --threads 8 would need 8 GiB: one frame at a time.
  s.image.width = s.image.height = 8192;
  EXPECT_EQ(frames_in_flight_that_fit(s, false), 1);
  EXPECT_EQ(frames_in_flight_that_fit(s, true), 1);
  EXPECT_DOUBLE_EQ(estimate_cost(s).memory.framebuffer, 8192.0 * 8192 * 16);
}

// One frame over the limit because of its framebuffer and its trails together: the message names
// the largest part.
TEST(SceneLimits, RefusesWhenOneFrameDoesNotFit) {
  Scene s = trail_scene(1, 100, 1, 100'000);     // 0.52 GiB of dots, 0.30 GiB of paths
  s.image.width = s.image.height = 8192;         // 1.25 GiB with the depth plane
  EXPECT_EQ(refusal(s, false), "");              // 1.82 GiB
  const std::string message = refusal(s, true);  // 2.07 GiB
  EXPECT_NE(message.find("too large to render"), std::string::npos) << message;
  EXPECT_NE(message.find("render a smaller image"), std::string::npos) << message;
}

TEST(SceneLimits, CountsTheFacesThatAreDrawn) {
  // The 8-cube's 1 792 squares (4 corners each): 1 792·4 + 7 168·4 bytes of lists once, and
  // 1 792·44 + 7 168·24 bytes and one A-buffer (16 MiB) per frame, only when face_opacity > 0.
  Scene s = trail_scene(0, 0, 0, 1);
  SceneObject cube;
  cube.name = "cube";
  cube.mesh = make_hypercube(8);
  cube.faced_shape = FacedShape::kHypercube;
  s.dim = 8;
  s.objects.push_back(cube);
  const SceneCost bare = estimate_cost(s);
  ensure_faces(s, false);
  ASSERT_EQ(s.objects[0].mesh.faces.size(), 1792u);
  const SceneCost hidden = estimate_cost(s);
  EXPECT_EQ(hidden.faces, 0);
  EXPECT_DOUBLE_EQ(hidden.memory.meshes - bare.memory.meshes, 1792.0 * 4 + 7168.0 * 4);
  EXPECT_DOUBLE_EQ(hidden.memory.geometry, bare.memory.geometry);
  s.objects[0].style.face_opacity = 0.2f;
  const SceneCost drawn = estimate_cost(s);
  EXPECT_EQ(drawn.faces, 1792);
  EXPECT_DOUBLE_EQ(drawn.memory.geometry - bare.memory.geometry,
                   1792.0 * 44 + 7168.0 * 24 + kFaceBufferBytes);
}

TEST(SceneLimits, EnsureFacesRefusesTooManyBeforeBuilding) {
  Scene s = trail_scene(0, 0, 0, 1);
  s.source_path = "big.json";
  SceneObject cube;
  cube.name = "cube";
  cube.mesh.vertices = Eigen::MatrixXd::Zero(20, 1);  // only its dimension matters here
  cube.faced_shape = FacedShape::kHypercube;
  s.objects.push_back(cube);
  try {
    ensure_faces(s, false);
    FAIL() << "the 20-cube's 49 807 360 squares were built";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("49 807 360 faces to draw"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(s.objects[0].mesh.faces.empty());
}

}  // namespace
}  // namespace ndr
