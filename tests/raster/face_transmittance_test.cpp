// The one-colour fast path for faces (raster/face_transmittance.h): on random overlapping
// polygons of one colour and several opacities it gives the A-buffer's picture within the stated
// float bound, with a fading depth cue, a depth plane, edges and dots among the faces, and on any
// number of threads; and it is not taken when the faces' colours differ.
#include <gtest/gtest.h>
#include <ndrender/raster/face_transmittance.h>
#include <ndrender/render/frame_renderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "render/test_scenes.h"

namespace ndr {
namespace {

using test::max_difference;

constexpr LinearRgb kBlue{0.2f, 0.45f, 0.85f};

// `objects` objects of `faces` random parallelograms each (planar and convex, so drawn exactly as
// given), all in kBlue at opacity 0.15, 0.3, 0.45 …, in 3-D under an orthographic camera: they
// cross each other in depth everywhere, up to objects × faces deep.
Scene random_faces(int objects, int faces, unsigned seed) {
  Scene scene = test::empty_scene(3, 160, 120);
  scene.camera.kind = ProjectionKind::kOrthographic;
  scene.image.background = {0.9f, 0.8f, 0.1f};
  scene.image.background_alpha = 0.6f;  // the alpha channel composites too (c̄_α = 1)
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(-1, 1), side(-1.2, 1.2);
  for (int o = 0; o < objects; ++o) {
    SceneObject object;
    object.name = "faces" + std::to_string(o);
    object.mesh.vertices.resize(3, 4 * faces);
    for (int f = 0; f < faces; ++f) {
      const Eigen::Vector3d a(coordinate(random), coordinate(random), coordinate(random));
      // Mostly facing the camera (small z), so that they overlap widely, still crossing in depth.
      const Eigen::Vector3d u(side(random), side(random), 0.5 * side(random));
      const Eigen::Vector3d v(side(random), side(random), 0.5 * side(random));
      object.mesh.vertices.col(4 * f) = a;
      object.mesh.vertices.col(4 * f + 1) = a + u;
      object.mesh.vertices.col(4 * f + 2) = a + u + v;
      object.mesh.vertices.col(4 * f + 3) = a + v;
      const std::uint32_t first = 4 * static_cast<std::uint32_t>(f);
      const std::uint32_t corners[4] = {first, first + 1, first + 2, first + 3};
      object.mesh.faces.push_back(corners);
      for (std::uint32_t k = 0; k < 4; ++k)
        object.mesh.edges.push_back({first + k, first + (k + 1) % 4});
    }
    object.style.edge_width_px = 0;
    object.style.vertex_radius_px = 0;
    object.style.depth_cue = DepthCue::kNone;
    object.style.face_color = kBlue;
    object.style.face_opacity = 0.15f * static_cast<float>(o + 1);
    scene.objects.push_back(std::move(object));
  }
  return scene;
}

struct Pictures {
  Framebuffer fast, exact;
  bool fast_taken = false, exact_taken = false;
};

Pictures render_both(const Scene& scene, bool with_depth = false, int threads = 1) {
  Pictures p;
  const FrameRenderer fast(scene), exact(scene, {}, FrameRenderer::FastPaths::kNone);
  FrameWorkspace w1, w2;
  fast.render(0, w1, p.fast, with_depth, threads);
  exact.render(0, w2, p.exact, with_depth, threads);
  p.fast_taken = fast.transmittance_color().has_value();
  p.exact_taken = exact.transmittance_color().has_value();
  return p;
}

// Pixels where the faces changed the background by more than `by` in some channel.
int covered_pixels(const Framebuffer& fb, const Scene& scene, float by) {
  const FrameRenderer renderer(scene);
  const Rgba bg = renderer.background();
  int n = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      const Rgba p = fb.at(x, y);
      n += std::abs(p.r - bg.r) > by || std::abs(p.b - bg.b) > by || std::abs(p.a - bg.a) > by;
    }
  return n;
}

// face_transmittance.h's bound for n fragments at a pixel: (7n + 4)·2⁻²⁴ per channel. The scenes
// below have at most objects × faces faces, so no pixel has more fragments than that.
float bound(int fragments) { return (7.0f * fragments + 4.0f) * std::ldexp(1.0f, -24); }

TEST(FaceTransmittance, RandomOverlappingFacesOfOneColourMatchTheABuffer) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    const Scene scene = random_faces(3, 8, seed);
    const Pictures p = render_both(scene);
    ASSERT_TRUE(p.fast_taken);
    ASSERT_FALSE(p.exact_taken);
    const float worst = max_difference(p.fast, p.exact);
    std::printf("seed %u: worst channel difference %.3g (bound %.3g for 24 layers)\n", seed, worst,
                bound(24));
    EXPECT_LE(worst, bound(24));
    // The faces are there and overlap: an eighth of the picture is covered, and hundreds of
    // pixels have α > 0.85, which takes at least two faces (one of opacity ≤ 0.45 over the
    // background's 0.6 gives at most 0.78).
    EXPECT_GT(covered_pixels(p.fast, scene, 0.05f), 160 * 120 / 8);
    int layered = 0;
    for (int y = 0; y < p.fast.height(); ++y)
      for (int x = 0; x < p.fast.width(); ++x) layered += p.fast.at(x, y).a > 0.85f;
    std::printf("  %d covered pixels, %d with two faces or more\n",
                covered_pixels(p.fast, scene, 0.05f), layered);
    EXPECT_GT(layered, 500);
  }
}

TEST(FaceTransmittance, FadingDepthCueAndTheDepthPlaneMatchTheABuffer) {
  // kFade changes α with depth but not the colour: one straight colour still, α per pixel.
  Scene scene = random_faces(2, 10, 7);
  for (SceneObject& o : scene.objects) {
    o.style.depth_cue = DepthCue::kFade;
    o.style.depth_cue_strength = 0.8f;
  }
  const Pictures p = render_both(scene, true);
  ASSERT_TRUE(p.fast_taken);
  EXPECT_LE(max_difference(p.fast, p.exact), bound(20));
  // The nearest depth is the minimum of the same float depths (face_sample) either way.
  int drawn = 0;
  for (int y = 0; y < p.fast.height(); ++y)
    for (int x = 0; x < p.fast.width(); ++x) {
      ASSERT_EQ(p.fast.depth_row(y)[x], p.exact.depth_row(y)[x]) << x << "," << y;
      drawn += std::isfinite(p.fast.depth_row(y)[x]);
    }
  EXPECT_GT(drawn, 160 * 120 / 8);
}

TEST(FaceTransmittance, EdgesAndDotsAmongTheFacesMatchTheABuffer) {
  // Pixels with a stroke keep the A-buffer (their faces' fragments are sorted with the stroke's);
  // the others use T. Edges of every face, dots at every corner, in other colours than the faces.
  Scene scene = random_faces(2, 8, 11);
  for (SceneObject& o : scene.objects) {
    o.style.edge_width_px = 1.5f;
    o.style.edge_color = {0.9f, 0.2f, 0.1f};
    o.style.vertex_radius_px = 2.5f;
    o.style.vertex_color = {0.1f, 0.9f, 0.3f};
  }
  const Pictures p = render_both(scene, true);
  ASSERT_TRUE(p.fast_taken);
  EXPECT_LE(max_difference(p.fast, p.exact), bound(16));
  for (int y = 0; y < p.fast.height(); ++y)
    for (int x = 0; x < p.fast.width(); ++x)
      ASSERT_EQ(p.fast.depth_row(y)[x], p.exact.depth_row(y)[x]) << x << "," << y;
  // And the strokes are drawn: the picture differs from the faces alone by far more than rounding.
  Scene faces_only = scene;
  for (SceneObject& o : faces_only.objects) o.style.edge_width_px = 0, o.style.vertex_radius_px = 0;
  EXPECT_GT(max_difference(p.fast, test::render(faces_only, 0, true)), 0.3f);
}

TEST(FaceTransmittance, ThreadsDoNotChangeThePicture) {
  // Larger than one tile (FrameRenderer::kFaceTile, 128 px, in a scene with faces) each way, so
  // that several threads draw tiles.
  Scene scene = random_faces(3, 6, 5);
  scene.image.width = 300;
  scene.image.height = 260;
  const Framebuffer one = test::render(scene, 0, false, 1);
  const Framebuffer three = test::render(scene, 0, false, 3);
  EXPECT_EQ(max_difference(one, three), 0.0f);
}

TEST(FaceTransmittance, FacesOfSeveralColoursFallBackToTheABuffer) {
  Scene scene = random_faces(2, 8, 3);
  ASSERT_TRUE(one_face_color(scene));
  // Another face_color on the second object.
  Scene two = scene;
  two.objects[1].style.face_color = {0.85f, 0.3f, 0.2f};
  EXPECT_FALSE(one_face_color(two));
  EXPECT_FALSE(FrameRenderer(two).transmittance_color());
  // The fallback is the faces' k-buffer (face_k_buffer.h): the forced A-buffer's picture within
  // its float bound, (7n + 2)·2⁻²⁴ for n = 16 layers (the fast path would paint both objects in
  // one colour, far from it).
  const Pictures p = render_both(two);
  EXPECT_FALSE(p.fast_taken);
  EXPECT_LE(max_difference(p.fast, p.exact), (7.0f * 16 + 2) * std::ldexp(1.0f, -24));
  // Per-face colours that differ; the same per-face colours are one colour.
  Scene per_face = scene;
  per_face.objects[0].face_colors.assign(8, kBlue);
  EXPECT_TRUE(one_face_color(per_face));
  per_face.objects[0].face_colors[5] = {0.2f, 0.45f, 0.86f};
  EXPECT_FALSE(one_face_color(per_face));
  // A hue depth cue changes the colour with depth; at strength 0, or toward the same colour, not.
  Scene hue = scene;
  hue.objects[0].style.depth_cue = DepthCue::kHue;
  hue.objects[0].style.depth_cue_strength = 0.5f;
  hue.objects[0].style.depth_color = {1, 1, 1};
  EXPECT_FALSE(one_face_color(hue));
  EXPECT_FALSE(render_both(hue).fast_taken);
  hue.objects[0].style.depth_color = kBlue;
  EXPECT_TRUE(one_face_color(hue));
  hue.objects[0].style.depth_color = {1, 1, 1};
  hue.objects[0].style.depth_cue_strength = 0;
  EXPECT_TRUE(one_face_color(hue));
  // An object whose faces are not drawn does not count.
  Scene hidden = two;
  hidden.objects[1].style.face_opacity = 0;
  EXPECT_TRUE(one_face_color(hidden));
  // No faces at all: nothing to take the path for.
  Scene none = scene;
  for (SceneObject& o : none.objects) o.style.face_opacity = 0;
  EXPECT_FALSE(one_face_color(none));
}

}  // namespace
}  // namespace ndr
