// The pipeline for one frame: the centre of projection lands on the centre pixel, the fit keeps
// every vertex inside the picture over the whole animation, edges behind an eye are clipped,
// far strokes are drawn under near ones, trails stay put, depth cueing.
#include <gtest/gtest.h>
#include <ndrender/projection/mesh_projection.h>
#include <ndrender/projection/view_transform.h>
#include <ndrender/raster/depth_cue.h>
#include <ndrender/render/frame_renderer.h>

#include <cmath>

#include "test_scenes.h"

namespace ndr {
namespace {

using test::render;

TEST(FrameRenderer, VertexAtTheCentreOfProjectionLandsOnTheCentrePixel) {
  // A vertex at the origin projects to the image-plane origin (eq. 15 with y = 0), and with an
  // explicit scale the image-plane origin is the picture centre: (80.5, 60.5) in a 161×121
  // picture, the centre of pixel (80, 60). A dot of radius ½ (tent filter) is brightest there,
  // symmetric about it, and its coverage-weighted centroid is that point (to float rounding).
  for (int n : {2, 3, 4, 7}) {
    Scene scene = test::empty_scene(n, 161, 121);
    scene.camera.scale = 100.0;
    scene.objects.push_back(test::point_object(Eigen::VectorXd::Zero(n), 0.5f));
    const Framebuffer fb = render(scene);
    double sum = 0, sx = 0, sy = 0;
    int bx = -1, by = -1;
    float best = -1;
    for (int y = 0; y < fb.height(); ++y)
      for (int x = 0; x < fb.width(); ++x) {
        const float v = fb.at(x, y).r;
        sum += v, sx += v * (x + 0.5), sy += v * (y + 0.5);
        if (v > best) best = v, bx = x, by = y;
      }
    EXPECT_EQ(bx, 80) << n;
    EXPECT_EQ(by, 60) << n;
    EXPECT_GT(best, fb.at(81, 60).r) << n;
    EXPECT_FLOAT_EQ(fb.at(79, 60).r, fb.at(81, 60).r) << n;
    EXPECT_FLOAT_EQ(fb.at(80, 59).r, fb.at(80, 61).r) << n;
    EXPECT_NEAR(sx / sum, 80.5, 1e-4) << n;
    EXPECT_NEAR(sy / sum, 60.5, 1e-4) << n;
  }
}

TEST(FrameRenderer, KnownPointLandsOnKnownPixel) {
  // The hand-worked point of the projection test, (1, 2, 3, 4) → (3/41, 6/41), at 410 px per
  // unit: (30, 60) px from the centre, y up → pixel centre (100.5 + 30, 100.5 − 60).
  Scene scene = test::empty_scene(4, 201, 201);
  scene.camera.steps = {{2.0, 3.0}, {1.5, 5.0}};
  scene.camera.scale = 410.0;
  scene.objects.push_back(test::point_object(Eigen::Vector4d(1, 2, 3, 4), 1.0f));
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  renderer.project(0, workspace);
  const PixelPoint p = workspace.list.geometry.vertices(0)[0].point;
  EXPECT_NEAR(p.x, 130.5, 1e-9);
  EXPECT_NEAR(p.y, 40.5, 1e-9);
}

TEST(FrameRenderer, FitKeepsEveryVertexInsideOverTheWholeAnimation) {
  Scene scene = test::empty_scene(5, 320, 200);
  scene.animation.frame_count = 24;
  scene.objects.push_back(test::turning_hypercube(5, 24, 2.0));
  const FrameRenderer renderer(scene);
  const double pad = scene.camera.margin * 200 + widest_stroke_px(scene);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  FrameWorkspace workspace;
  for (int f = 0; f < 24; ++f) {
    renderer.project(f, workspace);
    for (const PixelVertex& v : workspace.list.geometry.vertices(0)) {
      ASSERT_TRUE(v.visible);
      min_x = std::min(min_x, v.point.x), max_x = std::max(max_x, v.point.x);
      min_y = std::min(min_y, v.point.y), max_y = std::max(max_y, v.point.y);
    }
  }
  EXPECT_GE(min_x, pad);
  EXPECT_LE(max_x, 320 - pad);
  EXPECT_GE(min_y, pad);
  EXPECT_LE(max_y, 200 - pad);
  // And it is a fit: the tighter axis (height here) is filled to within a pixel of the room.
  EXPECT_NEAR(max_y - min_y, 200 - 2 * (pad + 1), 1.0);
}

TEST(FrameRenderer, EdgeThroughTheEyeIsClippedNotDrawnThroughInfinity) {
  // A 3-D edge from (0, 0, 0) (in front, d = 3) to (0, 1, −10) (behind the eye). Drawn without
  // clipping, the far end's image (f·y/(z + d) = 1/−7, below the centre) would put a stroke
  // below the centre. Clipped, the visible part runs from the centre straight up, out of the
  // picture: pixels above the centre are lit, below are not.
  Scene scene = test::empty_scene(3, 101, 101);
  scene.camera.scale = 100.0;
  SceneObject edge;
  edge.mesh.vertices = (Eigen::MatrixXd(3, 2) << 0, 0, 0, 1, 0, -10).finished();
  edge.mesh.edges = {{0, 1}};
  edge.style.vertex_radius_px = 0;
  edge.style.edge_width_px = 1;
  edge.style.depth_cue = DepthCue::kNone;
  scene.objects.push_back(edge);
  const Framebuffer fb = render(scene);
  // Lit: the 1-px white stroke covers its column by about 0.7, 0.47 in linear light with the
  // viewers' tone of a light border on black (raster/stroke_tone.h).
  for (int y = 0; y < 49; ++y) EXPECT_GT(fb.at(50, y).r, 0.3f) << "row " << y;
  for (int y = 52; y < 101; ++y) EXPECT_EQ(fb.at(50, y).r, 0.0f) << "row " << y;
  for (int y = 0; y < 101; ++y)
    for (int x = 0; x < 101; ++x) ASSERT_TRUE(std::isfinite(fb.at(x, y).r));
}

TEST(FrameRenderer, NearStrokesAreDrawnOverFarOnes) {
  // Two crossing 4-D edges, red near (y4 = −1) and blue far (y4 = +1): wherever they cross the
  // pixel is red, whichever comes first in the mesh.
  for (bool red_first : {true, false}) {
    Scene scene = test::empty_scene(4, 81, 81);
    scene.camera.scale = 300.0;
    SceneObject o;
    const double near = -1, far = 1;
    Eigen::MatrixXd v(4, 4);
    v << -0.5, 0.5, 0, 0,  //
        0, 0, -0.5, 0.5,   //
        0, 0, 0, 0,        //
        near, near, far, far;
    o.mesh.vertices = v;
    o.mesh.edges =
        red_first ? std::vector<Edge>{{0, 1}, {2, 3}} : std::vector<Edge>{{2, 3}, {0, 1}};
    o.style.vertex_radius_px = 0;
    o.style.edge_width_px = 3;
    o.style.depth_cue =
        DepthCue::kHue;  // near: the edge colour (red); far: the depth colour (blue)
    o.style.depth_cue_strength = 1;
    o.style.edge_color = {1, 0, 0};
    o.style.depth_color = {0, 0, 1};
    scene.objects.push_back(o);
    const Framebuffer fb = render(scene);
    EXPECT_GT(fb.at(40, 40).r, 0.99f) << red_first;
    EXPECT_LT(fb.at(40, 40).b, 0.01f) << red_first;
  }
}

TEST(FrameRenderer, TrailDotsStayWhereTheVertexWas) {
  // A point moving right by 4 px a frame; trail every 2 frames: frame 6 shows dots at frames
  // 0, 2, 4, 6, i.e. at x = 20, 28, 36, 44 (the dot of frame 6 under the vertex itself).
  Scene scene = test::empty_scene(2, 80, 20);
  scene.camera.scale = 1.0;
  scene.animation.frame_count = 10;
  SceneObject o = test::point_object(Eigen::Vector2d(0, 0), 0.0f);
  o.motion = PosePath({{0.0, {Eigen::Matrix2d::Identity(), Eigen::Vector2d(-20, 0)}},
                       {9.0, {Eigen::Matrix2d::Identity(), Eigen::Vector2d(16, 0)}}});
  Trail trail;
  trail.vertices = {0};
  trail.color = {1, 1, 1};
  trail.dot_radius_px = 1.0f;
  trail.every = 2;
  o.trails = {trail};
  scene.objects.push_back(o);
  const Framebuffer fb = render(scene, 6);
  // x = 40 + (−20 + 4k) px, pixel centre 0.5 right of that: pixel columns 20, 28, 36, 44.
  for (int x : {20, 28, 36, 44}) EXPECT_GT(fb.at(x, 10).r, 0.5f) << x;
  for (int x : {24, 32, 40, 48, 52}) EXPECT_LT(fb.at(x, 10).r, 0.01f) << x;
}

TEST(FrameRenderer, DepthPlaneHoldsTheNearestDepth) {
  Scene scene = test::empty_scene(3, 41, 41);
  scene.camera.scale = 100.0;
  scene.objects.push_back(test::point_object(Eigen::Vector3d(0, 0, 1), 3.0f));
  const Framebuffer fb = render(scene, 0, true);
  EXPECT_FLOAT_EQ(fb.depth_row(20)[20], 4.0f);  // z + d = 1 + 3
  EXPECT_TRUE(std::isinf(fb.depth_row(0)[0]));  // nothing drawn there
}

TEST(FrameRenderer, TileThreadsDoNotChangeThePicture) {
  // Tiles share no pixel and each draws its strokes in the frame's order: any thread count gives
  // the same floats.
  Scene scene = test::empty_scene(7, 300, 200);
  scene.animation.frame_count = 3;
  scene.objects.push_back(test::turning_hypercube(7, 3, 0.7));
  const FrameRenderer renderer(scene);
  FrameWorkspace w1, w3;
  Framebuffer one, three;
  renderer.render(1, w1, one, true, 1);
  renderer.render(1, w3, three, true, 3);
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 300; ++x) {
      const Rgba a = one.at(x, y), b = three.at(x, y);
      ASSERT_TRUE(a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a) << x << "," << y;
      ASSERT_EQ(one.depth_row(y)[x], three.depth_row(y)[x]);
    }
  }
}

TEST(FrameRenderer, PassesBinnedWhileTheOnesBeforeAreDrawnDoNotDependOnThreads) {
  // The 16-cube: 524 288 edges and 65 536 dots, five passes of kPreparedLimit, dealt out to the
  // passes in blocks (frame_renderer.h); on two threads each pass after the first is binned in
  // parts, tasks among the tiles of the pass before, into the other of the workspace's two
  // binned passes. Six tiles of one colour (the transmittance path), each carrying its
  // transmittance and opaque blocks from pass to pass, and binning skipping strokes that only
  // touch blocks opaque two passes before: the same floats on one thread and on two, and on two
  // again in the same workspace.
  static_assert(5 * TileScheduler::kPassStrokes > 16 * (1u << 15) + (1u << 16));
  static_assert(4 * TileScheduler::kPassStrokes < 16 * (1u << 15) + (1u << 16));
  Scene scene = test::empty_scene(16, 600, 400, 1.3, 3.0);
  SceneObject cube = test::turning_hypercube(16, 2, 0.7);
  cube.style.opacity = 0.02f;
  cube.style.edge_width_px = 1.0f;
  cube.style.vertex_radius_px = 1.0f;
  scene.objects.push_back(std::move(cube));
  const FrameRenderer renderer(scene);
  FrameWorkspace w1, w2;
  Framebuffer one, two;
  renderer.render(1, w1, one, false, 1);
  renderer.render(1, w2, two, false, 2);
  EXPECT_EQ(test::max_difference(one, two), 0.0f);
  renderer.render(1, w2, two, false, 2);  // the workspace's buffers again, swapped
  EXPECT_EQ(test::max_difference(one, two), 0.0f);
  EXPECT_GT(one.at(300, 200).a, 0.9f);  // thousands of strokes reached the middle
}

TEST(DepthCue, FadeAndHue) {
  ObjectStyle style;
  style.opacity = 0.8f;
  style.depth_cue_strength = 0.5f;
  style.depth_cue = DepthCue::kFade;
  const Rgba near = depth_cued_color({1, 0.5f, 0}, style, 0.0f);
  const Rgba far = depth_cued_color({1, 0.5f, 0}, style, 1.0f);
  EXPECT_FLOAT_EQ(near.a, 0.8f);
  EXPECT_FLOAT_EQ(far.a, 0.4f);  // 0.8 · (1 − 0.5)
  EXPECT_FLOAT_EQ(far.g, 0.2f);  // premultiplied: 0.5 · 0.4
  style.depth_cue = DepthCue::kHue;
  style.depth_color = {0, 0, 1};
  const Rgba hue = depth_cued_color({1, 0, 0}, style, 1.0f);
  EXPECT_FLOAT_EQ(hue.r, 0.4f);  // (1 − 0.5)·1 · 0.8
  EXPECT_FLOAT_EQ(hue.b, 0.4f);
  EXPECT_FLOAT_EQ(hue.a, 0.8f);
}

TEST(FrameRenderer, ProjectedVerticesMatchTheChainOneByOne) {
  // The block-wise vertex loop (mesh_projection.h) against the chain applied to each vertex.
  Scene scene = test::empty_scene(6, 64, 64);
  scene.objects.push_back(test::turning_hypercube(6, 10, 1.0));
  const ProjectionChain chain(scene.camera, 6);
  const AffineMap map = view_from_object(scene, scene.objects[0], 3.0);
  const Eigen::MatrixXd& v = scene.objects[0].mesh.vertices;
  int count = 0;
  project_vertices(chain, map, v, [&](Eigen::Index j, const std::optional<ProjectedPoint>& p) {
    const auto q = chain.project(map(v.col(j)));
    ASSERT_EQ(p.has_value(), q.has_value());
    EXPECT_NEAR((p->image - q->image).norm(), 0.0, 1e-12);
    ++count;
  });
  EXPECT_EQ(count, 64);
}

}  // namespace
}  // namespace ndr
