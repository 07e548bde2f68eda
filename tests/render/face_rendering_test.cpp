// Faces: filled in linear light with exact, order-independent transparency. The picture
// does not depend on the order of the faces; it matches an exact per-pixel sorted reference
// computed here by supersampling; edges composite with faces in depth order; a face through an
// eye is clipped, not drawn through infinity; a scene without faces draws as before.
#include <gtest/gtest.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/render/frame_renderer.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "test_scenes.h"

namespace ndr {
namespace {

using test::max_difference;
using test::render;

// A turning 4-cube with translucent faces, edges and dots.
Scene faced_cube(int width, int height) {
  Scene scene = test::empty_scene(4, width, height);
  SceneObject cube = test::turning_hypercube(4, 10, 0.7);
  build_polytope_faces(cube.mesh, FacedShape::kHypercube, false);
  cube.style.face_opacity = 0.45f;
  cube.style.face_color = {0.2f, 0.5f, 0.9f};
  scene.objects.push_back(std::move(cube));
  scene.animation.frame_count = 10;
  return scene;
}

TEST(FaceRendering, ShufflingTheFacesGivesTheSameImage) {
  Scene scene = faced_cube(240, 180);
  const Framebuffer before = render(scene, 4);
  // The same faces in a random order, each also starting at another corner and turning the other
  // way: the A-buffer sorts by depth, so only fragments at exactly equal depth (none here but
  // the shared sides, where the colours are equal) could change places.
  WireMesh& mesh = scene.objects[0].mesh;
  std::vector<std::size_t> order(mesh.faces.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 random(14);
  std::shuffle(order.begin(), order.end(), random);
  PolygonList shuffled;
  for (const std::size_t f : order) {
    std::vector<std::uint32_t> face(mesh.faces[f].begin(), mesh.faces[f].end());
    std::rotate(face.begin(), face.begin() + f % face.size(), face.end());
    if (f % 2) std::reverse(face.begin(), face.end());
    shuffled.push_back(face);
  }
  mesh.faces = shuffled;
  const Framebuffer after = render(scene, 4);
  // 1/255, one 8-bit step; float sums of the same fragments in the same order agree exactly,
  // so any difference comes from the rounding of the planes set up from rotated corner lists.
  EXPECT_LE(max_difference(before, after), 1.0f / 255);
  // And the faces are there: the picture differs from the one without them.
  scene.objects[0].style.face_opacity = 0;
  EXPECT_GT(max_difference(before, render(scene, 4)), 0.1f);
}

TEST(FaceRendering, TileThreadsAndBandsDoNotChangeThePicture) {
  const Scene scene = faced_cube(300, 200);
  const Framebuffer one = render(scene, 3, false, 1);
  const Framebuffer three = render(scene, 3, false, 3);
  EXPECT_EQ(max_difference(one, three), 0.0f);
}

// The reference: triangles in 3-D, orthographic, no edges or dots. Each pixel is the mean of
// 16×16 subsamples; each subsample composites every triangle containing it, sorted by the depth
// of its plane there, far to near, over the background. Simple and independent of the renderer's
// coverage, spans, planes and fragment lists (it shares only the projection of the corners).
struct Triangle {
  std::array<Eigen::Vector3d, 3> corners;  // x, y in pixels, depth
  LinearRgb color;
  float alpha;
};

Rgba reference_pixel(const std::vector<Triangle>& triangles, int x, int y, const Rgba& background) {
  constexpr int kSub = 16;
  Rgba sum{0, 0, 0, 0};
  std::vector<std::pair<double, const Triangle*>> hits;
  for (int sy = 0; sy < kSub; ++sy)
    for (int sx = 0; sx < kSub; ++sx) {
      const double px = x + (sx + 0.5) / kSub, py = y + (sy + 0.5) / kSub;
      hits.clear();
      for (const Triangle& t : triangles) {
        const Eigen::Vector3d &a = t.corners[0], &b = t.corners[1], &c = t.corners[2];
        const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
        const double wa = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / area;
        const double wb = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / area;
        const double wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        hits.push_back({wa * a.z() + wb * b.z() + wc * c.z(), &t});
      }
      std::sort(hits.begin(), hits.end(), [](auto& p, auto& q) { return p.first > q.first; });
      Rgba pixel = background;
      for (const auto& [depth, t] : hits) {
        const float keep = 1 - t->alpha;
        pixel = {t->color.r * t->alpha + pixel.r * keep, t->color.g * t->alpha + pixel.g * keep,
                 t->color.b * t->alpha + pixel.b * keep, t->alpha + pixel.a * keep};
      }
      sum.r += pixel.r, sum.g += pixel.g, sum.b += pixel.b, sum.a += pixel.a;
    }
  const float n = kSub * kSub;
  return {sum.r / n, sum.g / n, sum.b / n, sum.a / n};
}

TEST(FaceRendering, MatchesAnExactPerPixelSortedReference) {
  // Three interpenetrating translucent triangles (each pair crosses in depth inside the picture,
  // so no order of whole faces is right), in 3-D under an orthographic camera.
  Scene scene = test::empty_scene(3, 96, 72);
  scene.camera.kind = ProjectionKind::kOrthographic;
  SceneObject o;
  o.name = "triangles";
  o.mesh.vertices.resize(3, 9);
  o.mesh.vertices << -1, 1, 0, -1, 1, 0.2, -0.8, 0.9, -0.3,  //
      -0.8, -0.6, 0.9, 0.7, 0.8, -0.9, -0.2, 0.9, -0.9,      //
      0.6, -0.6, 0.0, -0.6, 0.6, 0.0, -0.5, -0.5, 0.7;
  for (std::uint32_t t = 0; t < 3; ++t) {
    const std::uint32_t face[3] = {3 * t, 3 * t + 1, 3 * t + 2};
    o.mesh.faces.push_back(face);
  }
  o.style.edge_width_px = 0;
  o.style.vertex_radius_px = 0;
  o.style.depth_cue = DepthCue::kNone;
  o.style.face_opacity = 0.5f;
  o.face_colors = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.9f, 0.1f}, {0.1f, 0.2f, 0.95f}};
  scene.objects.push_back(o);
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  Framebuffer fb;
  renderer.render(0, workspace, fb);

  std::vector<Triangle> triangles;
  for (int t = 0; t < 3; ++t) {
    Triangle tri{{}, o.face_colors[t], 0.5f};
    for (int k = 0; k < 3; ++k) {
      const auto p = renderer.chain().project(o.mesh.vertices.col(3 * t + k));
      ASSERT_TRUE(p);
      const Eigen::Vector2d px = renderer.framing().pixel_from_image(p->image);
      tri.corners[k] = {px.x(), px.y(), p->depth};
    }
    triangles.push_back(tri);
  }
  const Rgba background = renderer.background();
  double total = 0;
  float interior_worst = 0, worst = 0;
  int interior = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      const Rgba want = reference_pixel(triangles, x, y, background);
      const Rgba got = fb.at(x, y);
      const float e = std::max({std::abs(got.r - want.r), std::abs(got.g - want.g),
                                std::abs(got.b - want.b), std::abs(got.a - want.a)});
      total += e;
      worst = std::max(worst, e);
      // Interior: every subsample of the pixel (and of its neighbours) sees the same triangles,
      // so anti-aliasing plays no part and only the order of compositing matters.
      bool uniform = true;
      for (int dy = -1; dy <= 1 && uniform; ++dy)
        for (int dx = -1; dx <= 1 && uniform; ++dx) {
          const Rgba n = reference_pixel(triangles, std::clamp(x + dx, 0, fb.width() - 1),
                                         std::clamp(y + dy, 0, fb.height() - 1), background);
          uniform = std::abs(n.a - want.a) < 1e-6f && std::abs(n.r - want.r) < 1e-6f &&
                    std::abs(n.g - want.g) < 1e-6f && std::abs(n.b - want.b) < 1e-6f;
        }
      if (uniform) {
        ++interior;
        interior_worst = std::max(interior_worst, e);
      }
    }
  const double mean = total / (fb.width() * fb.height());
  std::printf("reference: %d interior pixels, worst %.2g; all pixels: mean %.3g, worst %.3g\n",
              interior, interior_worst, mean, worst);
  EXPECT_GT(interior, 2000);
  // Interior pixels: float rounding of the same "over" sums (1e-5), wherever the triangles cross.
  EXPECT_LT(interior_worst, 1e-5f);
  // Boundary pixels: a pixel's coverage as alpha (the renderer) against the mean of 256
  // subsamples (the reference) differs where two edges or crossings share a pixel; on average
  // it is well below one 8-bit step.
  EXPECT_LT(mean, 1.0 / 255);
  EXPECT_LT(worst, 0.25f);
}

TEST(FaceRendering, EdgesCompositeWithFacesInDepthOrder) {
  // An opaque square face at depth 0 (3-D, orthographic) and two edges crossing it, one nearer
  // (y₃ = −0.5) and one farther (y₃ = +0.5): the nearer shows over the face, the farther is hidden.
  Scene scene = test::empty_scene(3, 80, 80);
  scene.camera.kind = ProjectionKind::kOrthographic;
  scene.camera.scale = 30.0;
  SceneObject o;
  o.name = "square";
  o.mesh.vertices.resize(3, 8);
  o.mesh.vertices << -1, 1, 1, -1, -1.2, 1.2, -1.2, 1.2,  //
      -1, -1, 1, 1, 0.5, 0.5, -0.5, -0.5,                 //
      0, 0, 0, 0, -0.5, -0.5, 0.5, 0.5;
  o.mesh.edges = {{4, 5}, {6, 7}};
  const std::uint32_t face[4] = {0, 1, 2, 3};
  o.mesh.faces.push_back(face);
  o.style.vertex_radius_px = 0;
  o.style.edge_width_px = 3;
  o.style.edge_color = {1, 1, 1};
  o.style.face_color = {0, 0, 1};
  o.style.face_opacity = 1;
  o.style.depth_cue = DepthCue::kNone;
  scene.objects.push_back(o);
  const Framebuffer fb = render(scene);
  // Image y points up: the near edge (y = +0.5) is 15 px above the centre, the far one below.
  const Rgba near_edge = fb.at(40, 40 - 15), far_edge = fb.at(40, 40 + 15);
  EXPECT_GT(near_edge.r, 0.9f);  // white over the face
  EXPECT_LT(far_edge.r, 1e-4f);  // behind the opaque face: only its blue
  EXPECT_GT(far_edge.b, 0.99f);
  // Beside the square the far edge shows again.
  EXPECT_GT(fb.at(40 - 34, 40 + 15).r, 0.9f);
}

TEST(FaceRendering, FaceThroughTheEyeIsClipped) {
  // A 4-D square one of whose corners is behind the first eye (y₄ + d ≤ near): the part in front
  // is drawn, finite and inside the picture's range, the rest not at all.
  Scene scene = test::empty_scene(4, 120, 90);
  scene.camera.scale = 60.0;
  SceneObject o;
  o.name = "square";
  o.mesh.vertices.resize(4, 4);
  o.mesh.vertices << -0.5, 0.5, 0.5, -0.5,  //
      -0.5, -0.5, 0.5, 0.5,                 //
      0, 0, 0, 0,                           //
      0, 0, -3.5, 0;
  const std::uint32_t face[4] = {0, 1, 2, 3};
  o.mesh.faces.push_back(face);
  o.style.edge_width_px = 0;
  o.style.vertex_radius_px = 0;
  o.style.face_opacity = 0.5f;
  o.style.depth_cue = DepthCue::kNone;
  scene.objects.push_back(o);
  const Framebuffer fb = render(scene);
  double ink = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      const Rgba p = fb.at(x, y);
      ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.a));
      ASSERT_LE(p.a, 1.0f + 1e-5f);
      ink += p.b;
    }
  EXPECT_GT(ink, 10.0);  // the front part is drawn
}

}  // namespace
}  // namespace ndr
