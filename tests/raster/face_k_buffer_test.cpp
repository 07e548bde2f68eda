// The k-buffer of faces in several colours (raster/face_k_buffer.h): random overlapping faces of
// several colours, crossing each other in depth, give the A-buffer's picture within the stated
// float bound, unlit and lit, with a depth cue, with a depth plane, with edges and dots among
// them, with bands thinner than a block, on any number of threads; the portable and AVX2 kernels
// give the same bits; and pixels out of order fall back to the A-buffer.
#include <gtest/gtest.h>
#include <ndrender/raster/face_block_kernel.h>
#include <ndrender/raster/face_transmittance.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_loader.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "render/test_scenes.h"

namespace ndr {
namespace face_k_buffer_test {
namespace {

using test::max_difference;

// `faces` random parallelograms in 3-D under an orthographic camera, each of a random colour
// among `colours`, opacities 0.2 to 0.9: they tilt in every direction and cross each other in
// depth.
Scene random_faces(int faces, int colours, unsigned seed, int width = 160, int height = 120) {
  Scene scene = test::empty_scene(3, width, height);
  scene.camera.kind = ProjectionKind::kOrthographic;
  scene.image.background = {0.9f, 0.8f, 0.1f};
  scene.image.background_alpha = 0.6f;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(-1, 1), side(-1.2, 1.2);
  std::uniform_real_distribution<float> unit(0, 1);
  std::uniform_int_distribution<int> colour(0, colours - 1);
  for (int o = 0; o < 3; ++o) {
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
    std::vector<LinearRgb> palette;
    for (int c = 0; c < colours; ++c) palette.push_back({unit(random), unit(random), unit(random)});
    for (int f = 0; f < faces; ++f) object.face_colors.push_back(palette[colour(random)]);
    object.style.edge_width_px = 0;
    object.style.vertex_radius_px = 0;
    object.style.depth_cue = DepthCue::kNone;
    object.style.face_opacity = 0.2f + 0.35f * static_cast<float>(o);
    scene.objects.push_back(std::move(object));
  }
  return scene;
}

// face_block_kernel.h's bound for n fragments at a pixel, (7n + 2)·2⁻²⁴ per channel, for every
// face of the scene at one pixel.
float bound(int fragments) { return (7.0f * fragments + 2.0f) * std::ldexp(1.0f, -24); }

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

void expect_same_depths(const Pictures& p) {
  for (int y = 0; y < p.fast.height(); ++y)
    for (int x = 0; x < p.fast.width(); ++x)
      ASSERT_EQ(p.fast.depth_row(y)[x], p.exact.depth_row(y)[x]) << x << "," << y;
}

TEST(FaceKBuffer, RandomFacesOfSeveralColoursMatchTheABuffer) {
  float largest = 0;  // the k-buffer, not the A-buffer, drew them: not the same bits everywhere
  for (const int colours : {2, 5}) {
    for (const unsigned seed : {1u, 2u, 3u, 4u}) {
      const Scene scene = random_faces(12, colours, seed);
      ASSERT_FALSE(one_face_color(scene));
      const Pictures p = render_both(scene, true);
      const float worst = max_difference(p.fast, p.exact);
      std::printf("%d colours, seed %u: worst channel difference %.3g (bound %.3g for 36 layers)\n",
                  colours, seed, worst, bound(36));
      EXPECT_LE(worst, bound(36));
      expect_same_depths(p);
      largest = std::max(largest, worst);
    }
  }
  EXPECT_GT(largest, 0.0f);
}

TEST(FaceKBuffer, DepthCuesAndLitFacesMatchTheABuffer) {
  for (const DepthCue cue : {DepthCue::kFade, DepthCue::kHue}) {
    for (const FaceShading shading :
         {FaceShading::kNone, FaceShading::kFlat, FaceShading::kSmooth}) {
      Scene scene = random_faces(10, 3, 7);
      for (SceneObject& o : scene.objects) {
        o.style.depth_cue = cue;
        o.style.depth_cue_strength = 0.7f;
        o.style.depth_color = {0.1f, 0.1f, 0.6f};
        o.style.face_shading = shading;
      }
      const Pictures p = render_both(scene, true);
      const float worst = max_difference(p.fast, p.exact);
      std::printf("cue %d, shading %d: worst channel difference %.3g (bound %.3g)\n", int(cue),
                  int(shading), worst, bound(30));
      EXPECT_LE(worst, bound(30));
      expect_same_depths(p);
    }
  }
}

TEST(FaceKBuffer, EdgesAndDotsAmongTheFacesMatchTheABuffer) {
  Scene scene = random_faces(8, 3, 11);
  for (SceneObject& o : scene.objects) {
    o.style.edge_width_px = 1.5f;
    o.style.edge_color = {0.9f, 0.2f, 0.1f};
    o.style.vertex_radius_px = 2.5f;
    o.style.vertex_color = {0.1f, 0.9f, 0.3f};
  }
  for (const bool depth : {false, true}) {
    const Pictures p = render_both(scene, depth);
    EXPECT_LE(max_difference(p.fast, p.exact), bound(24));
  }
}

TEST(FaceKBuffer, TheGallerysColouredCellsMatchTheABuffer) {
  // Cells in seven colours with edges over them: tiles where faces and edges meet, and rows of a
  // tile with edges but no face (the A-buffer's).
  const Scene scene = load_scene(NDRENDER_SOURCE_DIR "/scenes/cell120_cells.json");
  ASSERT_FALSE(one_face_color(scene));
  for (const int frame : {0, 10}) {
    const FrameRenderer fast(scene), exact(scene, {}, FrameRenderer::FastPaths::kNone);
    FrameWorkspace w1, w2;
    Framebuffer a, b;
    fast.render(frame, w1, a, false, 1);
    exact.render(frame, w2, b, false, 1);
    const float worst = max_difference(a, b);
    std::printf("frame %d: worst channel difference %.3g (bound %.3g for 60 layers)\n", frame,
                worst, bound(60));
    EXPECT_LE(worst, bound(60));
  }
}

TEST(FaceKBuffer, ManyLayersMarkPixelsAndStillMatchTheABuffer) {
  // 3 × 60 faces over a small picture: pixels 60 layers deep, their fragments far out of any
  // one order, so that many are marked and drawn by the A-buffer.
  const Scene scene = random_faces(60, 4, 21, 96, 80);
  const Pictures p = render_both(scene, true);
  const float worst = max_difference(p.fast, p.exact);
  std::printf("180 faces: worst channel difference %.3g (bound %.3g)\n", worst, bound(180));
  EXPECT_LE(worst, bound(180));
  expect_same_depths(p);
}

TEST(FaceKBuffer, ThreadsDoNotChangeThePicture) {
  Scene scene = random_faces(10, 3, 5, 300, 260);
  EXPECT_EQ(max_difference(test::render(scene, 0, false, 1), test::render(scene, 0, false, 3)),
            0.0f);
}

// The SIMD tables this build and CPU have.
std::vector<const RasterKernels*> simd_tables() {
  std::vector<const RasterKernels*> tables;
  if (avx2_raster_kernels()) tables.push_back(avx2_raster_kernels());
  if (avx512_raster_kernels()) tables.push_back(avx512_raster_kernels());
  return tables;
}

TEST(FaceKBuffer, PortableAndSimdKernelsGiveTheSameBits) {
  const std::vector<const RasterKernels*> tables = simd_tables();
  if (tables.empty())
    GTEST_SKIP() << "this build or CPU has no AVX2: only the portable kernels run here";
  for (const RasterKernels* avx2 : tables) {
    std::printf("portable against %s\n", avx2->name);
    for (const unsigned seed : {1u, 2u}) {
      Scene scene = random_faces(40, 4, seed, 200, 150);
      scene.objects[1].style.depth_cue = DepthCue::kHue;
      scene.objects[1].style.depth_cue_strength = 0.5f;
      scene.objects[2].style.face_shading = FaceShading::kSmooth;
      const FrameRenderer portable(scene, {}, FrameRenderer::FastPaths::kAll,
                                   &portable_raster_kernels());
      const FrameRenderer simd(scene, {}, FrameRenderer::FastPaths::kAll, avx2);
      Framebuffer a, b;
      FrameWorkspace w1, w2;
      portable.render(0, w1, a, true, 1);
      simd.render(0, w2, b, true, 1);
      EXPECT_EQ(max_difference(a, b), 0.0f);
      for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) ASSERT_EQ(a.depth_row(y)[x], b.depth_row(y)[x]);
    }
  }
}

// A block of 8 × 8 pixels covered whole by faces of constant depths, handed to each kernel in
// `depths` order: returns the pixels it marked, and the first pixel's colour in `pixel`.
std::size_t composite(const RasterKernels& kernels, const std::vector<float>& depths,
                      float (&pixel)[4], std::uint32_t flags = 0) {
  std::vector<PreparedFace> faces;
  std::vector<std::uint32_t> entries;
  for (std::size_t i = 0; i < depths.size(); ++i) {
    PreparedFace f;
    f.x0 = 0, f.y0 = 0, f.x1 = 8, f.y1 = 8;
    f.d0 = depths[i];
    const float shade = 0.2f + 0.1f * static_cast<float>(i);  // a colour per face
    f.near_color = f.far_color = Rgba{shade * 0.3f, 0.3f - shade * 0.2f, 0.1f, 0.3f};
    faces.push_back(f);
    entries.push_back(static_cast<std::uint32_t>(i) | kFaceBlockInterior | kFaceBlockConstant |
                      flags);
  }
  std::vector<float> pixels(8 * 8 * 4, 0.5f);
  std::vector<std::uint8_t> marks(64, 0);
  const FaceBlock block{faces.data(),
                        nullptr,
                        entries.data(),
                        entries.size(),
                        0,
                        0,
                        8,
                        8,
                        pixels.data(),
                        32,
                        nullptr,
                        8,
                        marks.data(),
                        8};
  const std::size_t marked = kernels.composite_face_block(block);
  for (int c = 0; c < 4; ++c) pixel[c] = pixels[c];
  return marked;
}

TEST(FaceKBuffer, KernelMarksFragmentsFartherThanItsSlotsAllow) {
  std::vector<const RasterKernels*> tables{&portable_raster_kernels()};
  for (const RasterKernels* simd : simd_tables()) tables.push_back(simd);
  for (const RasterKernels* kernels : tables) {
    // Far to near, or near to far, or out of order by fewer places than the slots (2): exact.
    float in_order[4], reversed[4], swapped[4], expected[4] = {0.5f, 0.5f, 0.5f, 0.5f};
    EXPECT_EQ(composite(*kernels, {5, 4.5f, 4, 3, 2}, in_order), 0u) << kernels->name;
    EXPECT_EQ(composite(*kernels, {2, 3, 4, 4.5f, 5}, reversed), 0u) << kernels->name;
    EXPECT_EQ(composite(*kernels, {5, 4, 4.5f, 2, 3}, swapped), 0u) << kernels->name;
    // "Over" far to near, as the A-buffer composites: the in-order list's faces 0, 1, … 4.
    for (int i = 0; i < 5; ++i) {
      const float shade = 0.2f + 0.1f * static_cast<float>(i);
      composite_over(expected, Rgba{shade * 0.3f, 0.3f - shade * 0.2f, 0.1f, 0.3f});
    }
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(in_order[c], expected[c], bound(5)) << c;
    // Two nearer fragments are kept apart and two folded (depths 5 and 4); 4.5 arrives last,
    // between the folded ones: every pixel is marked and left as it was. So is an equal depth.
    float marked[4];
    EXPECT_EQ(composite(*kernels, {5, 4, 3, 2, 4.5f}, marked), 64u) << kernels->name;
    EXPECT_EQ(marked[0], 0.5f);
    EXPECT_EQ(composite(*kernels, {5, 3, 3}, marked), 64u) << kernels->name;
  }
}

TEST(FaceKBuffer, KernelTakesFacesNearerThanAllBeforeThemWithoutComparing) {
  // Faces far to near, each nearer than all before it: flagged kFaceBlockNearest (as
  // FaceKBuffer flags them), the kernel gives the bits of the general insertion, with no mark.
  std::vector<const RasterKernels*> tables{&portable_raster_kernels()};
  for (const RasterKernels* simd : simd_tables()) tables.push_back(simd);
  for (const RasterKernels* kernels : tables) {
    for (const std::vector<float>& depths :
         {std::vector<float>{5}, {5, 4.5f}, {5, 4.5f, 4, 3, 2}, {9, 8, 7, 6, 5, 4, 3, 2, 1}}) {
      float general[4], nearest[4];
      EXPECT_EQ(composite(*kernels, depths, general), 0u) << kernels->name;
      EXPECT_EQ(composite(*kernels, depths, nearest, kFaceBlockNearest), 0u) << kernels->name;
      for (int c = 0; c < 4; ++c) EXPECT_EQ(general[c], nearest[c]) << kernels->name << " " << c;
    }
  }
}

TEST(FaceKBuffer, DeepBlocksKeepMoreSlots) {
  // Faces far to near but one, which arrives `late` places after its turn. A block of more than
  // kFaceBlockDeep faces keeps 4 slots, of more than kFaceBlockDeeper 8, of more than
  // kFaceBlockDeepest 16: a fragment that late by the slots or fewer marks nothing; one place
  // later, with fragments on both sides of it folded, every pixel is marked.
  std::vector<const RasterKernels*> tables{&portable_raster_kernels()};
  for (const RasterKernels* simd : simd_tables()) tables.push_back(simd);
  const auto delayed = [](int faces, int late) {
    std::vector<float> depths;
    for (int i = 0; i < faces; ++i) depths.push_back(200.0f - static_cast<float>(i));
    std::rotate(depths.begin() + 10, depths.begin() + 11, depths.begin() + 11 + late);
    return depths;
  };
  for (const RasterKernels* kernels : tables) {
    float pixel[4];
    for (const auto& [faces, slots] : {std::pair{30, 4}, {64, 8}, {112, 16}}) {
      EXPECT_EQ(composite(*kernels, delayed(faces, slots), pixel), 0u)
          << kernels->name << " " << faces;
      EXPECT_EQ(composite(*kernels, delayed(faces, slots + 1), pixel), 64u)
          << kernels->name << " " << faces;
    }
  }
}

}  // namespace
}  // namespace face_k_buffer_test
}  // namespace ndr
