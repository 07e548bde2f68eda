// The lit faces' fast path (raster/shaded_face_stream.h): random overlapping lit faces of one
// colour, crossing each other in depth, give the A-buffer's picture within the stated float bound,
// flat and smooth, with a depth plane, with edges and dots among them, on any number of threads;
// and it is taken only for lit faces of one colour.
#include <gtest/gtest.h>
#include <ndrender/raster/face_transmittance.h>
#include <ndrender/raster/shaded_face_stream.h>
#include <ndrender/render/frame_renderer.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "render/test_scenes.h"

namespace ndr {
namespace shaded_stream_test {
namespace {

using test::max_difference;

constexpr LinearRgb kBlue{0.2f, 0.45f, 0.85f};

// `objects` objects of `faces` random parallelograms each in kBlue, opacities 0.3, 0.6, 0.9 …
// (capped at 0.9), lit with `shading`, in 3-D under an orthographic camera: they tilt in every
// direction, so their shades differ, and cross each other in depth.
Scene random_lit_faces(int objects, int faces, unsigned seed, FaceShading shading) {
  Scene scene = test::empty_scene(3, 160, 120);
  scene.camera.kind = ProjectionKind::kOrthographic;
  scene.image.background = {0.9f, 0.8f, 0.1f};
  scene.image.background_alpha = 0.6f;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(-1, 1), side(-1.2, 1.2);
  for (int o = 0; o < objects; ++o) {
    SceneObject object;
    object.name = "faces" + std::to_string(o);
    object.mesh.vertices.resize(3, 4 * faces);
    for (int f = 0; f < faces; ++f) {
      const Eigen::Vector3d a(coordinate(random), coordinate(random), coordinate(random));
      const Eigen::Vector3d u(side(random), side(random), side(random));
      const Eigen::Vector3d v(side(random), side(random), side(random));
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
    object.style.face_opacity = std::min(0.9f, 0.3f * static_cast<float>(o + 1));
    object.style.face_shading = shading;
    scene.objects.push_back(std::move(object));
  }
  return scene;
}

// shaded_face_stream.h's bound for n fragments at a pixel: (10n + 3)·2⁻²⁴ per channel.
float bound(int fragments) { return (10.0f * fragments + 3.0f) * std::ldexp(1.0f, -24); }

struct Pictures {
  Framebuffer fast, exact;
};

Pictures render_both(const Scene& scene, bool with_depth = false, int threads = 1) {
  Pictures p;
  const FrameRenderer fast(scene), exact(scene, {}, FrameRenderer::FastPaths::kNone);
  FrameWorkspace w1, w2;
  fast.render(0, w1, p.fast, with_depth, threads);
  exact.render(0, w2, p.exact, with_depth, threads);
  return p;
}

TEST(ShadedFaceStream, RandomLitFacesMatchTheABuffer) {
  for (const FaceShading shading : {FaceShading::kFlat, FaceShading::kSmooth}) {
    for (const unsigned seed : {1u, 2u, 3u}) {
      const Scene scene = random_lit_faces(3, 8, seed, shading);
      ASSERT_TRUE(one_lit_face_color(scene));
      const Pictures p = render_both(scene, true);
      const float worst = max_difference(p.fast, p.exact);
      std::printf("%s, seed %u: worst channel difference %.3g (bound %.3g for 24 layers)\n",
                  shading == FaceShading::kFlat ? "flat" : "smooth", seed, worst, bound(24));
      EXPECT_LE(worst, bound(24));
      for (int y = 0; y < p.fast.height(); ++y)
        for (int x = 0; x < p.fast.width(); ++x)
          ASSERT_EQ(p.fast.depth_row(y)[x], p.exact.depth_row(y)[x]) << x << "," << y;
      // The shades show: the lit picture is far from the same faces unlit.
      Scene unlit = scene;
      for (SceneObject& o : unlit.objects) o.style.face_shading = FaceShading::kNone;
      EXPECT_GT(max_difference(p.fast, test::render(unlit)), 0.1f);
    }
  }
}

TEST(ShadedFaceStream, EdgesAndDotsAmongLitFacesMatchTheABuffer) {
  Scene scene = random_lit_faces(2, 8, 11, FaceShading::kFlat);
  for (SceneObject& o : scene.objects) {
    o.style.edge_width_px = 1.5f;
    o.style.edge_color = {0.9f, 0.2f, 0.1f};
    o.style.vertex_radius_px = 2.5f;
    o.style.vertex_color = {0.1f, 0.9f, 0.3f};
  }
  const Pictures p = render_both(scene, true);
  EXPECT_LE(max_difference(p.fast, p.exact), bound(16));
}

TEST(ShadedFaceStream, ThreadsDoNotChangeThePicture) {
  Scene scene = random_lit_faces(3, 6, 5, FaceShading::kSmooth);
  scene.image.width = 300;
  scene.image.height = 260;
  EXPECT_EQ(max_difference(test::render(scene, 0, false, 1), test::render(scene, 0, false, 3)),
            0.0f);
}

TEST(ShadedFaceStream, TakenOnlyForLitFacesOfOneColour) {
  const Scene lit = random_lit_faces(2, 4, 3, FaceShading::kFlat);
  EXPECT_TRUE(one_lit_face_color(lit));
  EXPECT_FALSE(one_face_color(lit));  // the shades make the colours differ
  Scene unlit = lit;
  for (SceneObject& o : unlit.objects) o.style.face_shading = FaceShading::kNone;
  EXPECT_FALSE(one_lit_face_color(unlit));
  Scene two = lit;
  two.objects[1].style.face_color = {0.85f, 0.3f, 0.2f};
  EXPECT_FALSE(one_lit_face_color(two));
  // Faces of two colours take the k-buffer (face_k_buffer.h), within its bound (7n + 2)·2⁻²⁴,
  // below this one.
  const Pictures p = render_both(two);
  EXPECT_LE(max_difference(p.fast, p.exact), bound(8));
}

}  // namespace
}  // namespace shaded_stream_test
}  // namespace ndr
