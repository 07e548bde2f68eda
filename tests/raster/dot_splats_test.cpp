// The dot splats (raster/dot_splats.h, splat_layer.h) against the reference (FastPaths::kNone: the
// sorted draw list, every dot a generic stroke "over" the frame far to near, OrderedCompositor).
// Dense tiles draw near to far "under" a layer and skip dots already hidden to within ε, so
// each channel may differ by less than ε, plus the rounding of "under" against "over": float
// operations in another order, a few ulps of 1 per layer, a few hundred layers at most here,
// bounded by kRounding = 2⁻¹⁴ (the largest seen is about 10⁻⁵). With ε = 0 (skip only what is
// exactly hidden) only the rounding remains. Tiles of few coats, and every tile with a depth
// plane, draw "over" far to near through the reference's own operations: bit for bit. Random clouds
// (seed printed): several objects, per-vertex colours and radii (some past the batched kernel's
// reach), opaque and translucent dots, depth cues, equal depths (ties keep scene order: a wrong
// order would move a pixel by up to a whole colour), dots across tile borders and off the picture,
// sparse and dense tiles, one and two threads. Both kernel levels: the ctest
// DotSplatsPortableKernels runs these with NDRENDER_SIMD=portable, and
// PortableKernelGivesTheSameBits compares the two directly.
#include <gtest/gtest.h>
#include <ndrender/raster/dot_splats.h>
#include <ndrender/render/frame_renderer.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "render/test_scenes.h"

namespace ndr {
namespace {

using test::empty_scene;
using test::max_difference;
using test::turning_hypercube;

constexpr float kRounding = 1.0f / 16384;

TEST(DotSplats, DepthKeysSortFarFirstAndRoundTrip) {
  const float depths[] = {-1e30f, -2.5f, -1.0f, -1e-30f, 0.0f, 1e-30f, 0.5f, 1.0f, 3e38f};
  for (std::size_t i = 0; i + 1 < std::size(depths); ++i)
    EXPECT_GT(depth_key(depths[i]), depth_key(depths[i + 1])) << depths[i];
  EXPECT_EQ(depth_key(-0.0f), depth_key(0.0f));  // equal depths tie
  for (const float d : depths) EXPECT_EQ(key_depth(depth_key(d)), d);
}

TEST(DotSplats, RadixSortIsStable) {
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{5000}}) {
    std::vector<std::uint64_t> entries(n), scratch(n);
    for (std::size_t i = 0; i < n; ++i) {
      // Few distinct keys (ties) in some digits, all digits in others.
      const std::uint32_t key = (i % 3 == 0) ? static_cast<std::uint32_t>(rng() % 5) << 16
                                             : static_cast<std::uint32_t>(rng());
      entries[i] = (std::uint64_t{key} << 32) | i;
    }
    std::vector<std::uint64_t> expected = entries;
    std::stable_sort(expected.begin(), expected.end(),
                     [](std::uint64_t a, std::uint64_t b) { return (a >> 32) < (b >> 32); });
    radix_sort_keys(entries.data(), scratch.data(), n);
    EXPECT_EQ(entries, expected);
  }
}

// A random cloud of `count` dots in 4-D over a width × height picture; `opaque`: every object at
// opacity 1 (so that dense tiles hide most dots) and an orthographic camera (the vertices then take
// FrameGeometry's affine map, the reference's the chain: positions equal up to rounding).
Scene random_cloud(std::mt19937& rng, int count, int width, int height, bool opaque) {
  Scene scene = empty_scene(4, width, height, opaque ? 1.3 : 1.0);
  if (opaque) scene.camera.kind = ProjectionKind::kOrthographic;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int o = 0; o < 3; ++o) {
    SceneObject object;
    object.name = "cloud" + std::to_string(o);
    const int n = o == 2 ? 40 : count;  // the last one sparse
    object.mesh.vertices.resize(4, n);
    for (int i = 0; i < n; ++i) {
      // Object 0 clustered (deep overdraw), the others spread.
      const double spread = o == 0 ? 0.3 : 1.0;
      for (int k = 0; k < 4; ++k) object.mesh.vertices(k, i) = spread * u(rng);
      // Some exact ties in depth (the removed coordinates) with earlier points.
      if (i > 10 && i % 7 == 0)
        object.mesh.vertices.col(i).tail(2) = object.mesh.vertices.col(i - 5).tail(2);
      // Some far outside the picture.
      if (i % 97 == 0) object.mesh.vertices(0, i) = 40.0;
    }
    object.style.vertex_radius_px = 1.0f + 1.5f * static_cast<float>(o);
    object.style.opacity = opaque ? 1.0f : 0.4f + 0.3f * static_cast<float>(o);
    object.style.depth_cue = o == 0 ? DepthCue::kFade : DepthCue::kHue;
    for (int i = 0; i < n; ++i) {
      object.vertex_colors.push_back({unit(rng), unit(rng), unit(rng)});
      // Radii from 0.25 to 20 px: the largest past the batched kernel's reach.
      if (o == 1) {
        const float r = SceneObject::kVertexRadiusStep * static_cast<float>(1 + rng() % 80);
        object.vertex_radii_px.push_back(r);
      }
    }
    scene.objects.push_back(std::move(object));
  }
  return scene;
}

// The dot path's frame against the reference's, twice into the same framebuffers (the second
// frame restores what the first drew): within `bound` per channel, or bit for bit if 0; the depth
// plane within `depth_bound`, or bit for bit if 0.
void expect_reference_picture(const Scene& scene, bool depth, int threads, float skip, float bound,
                              float depth_bound = 0) {
  const FrameRenderer fast(scene), reference(scene, {}, FrameRenderer::FastPaths::kNone);
  FrameWorkspace wf, wr;
  Framebuffer ff, fr;
  for (int pass = 0; pass < 2; ++pass) {
    if (skip == kSkipTransmittance) {
      fast.render(0, wf, ff, depth, threads);
    } else {  // the same steps as FrameRenderer::render, with another ε
      fast.project(0, wf, FrameRenderer::DrawOrder::kAny, threads);
      if (ff.width() != scene.image.width) ff = Framebuffer(scene.image.width, scene.image.height);
      ff.set_background(wf.list.items->background());
      draw_dot_frame(wf.list, wf.raster.dots, ff, threads, nullptr, skip);
    }
    reference.render(0, wr, fr, depth, 1);
    ASSERT_TRUE(wf.list.dots_unsorted);
    ASSERT_FALSE(wr.list.dots_unsorted);
    const float worst = max_difference(ff, fr);
    if (bound == 0) {
      EXPECT_EQ(std::memcmp(ff.data(), fr.data(), sizeof(float) * 4 * ff.width() * ff.height()), 0)
          << "largest difference " << worst;
    } else {
      EXPECT_LE(worst, bound);
    }
    if (!depth) continue;
    if (depth_bound == 0) {
      EXPECT_EQ(
          std::memcmp(ff.depth_data(), fr.depth_data(), sizeof(float) * ff.width() * ff.height()),
          0);
      continue;
    }
    float depth_worst = 0;
    for (int y = 0; y < ff.height(); ++y)
      for (int x = 0; x < ff.width(); ++x)
        if (ff.depth_row(y)[x] != fr.depth_row(y)[x])  // +∞ where nothing was drawn
          depth_worst = std::max(depth_worst, std::abs(ff.depth_row(y)[x] - fr.depth_row(y)[x]));
    EXPECT_LE(depth_worst, depth_bound);
  }
}

TEST(DotSplats, RandomCloudsAreTheReferencePictureWithinTheBound) {
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  for (const bool opaque : {false, true}) {
    for (const int count : {300, 20000}) {  // sparse tiles (marked dot by dot), dense tiles
      const Scene scene = random_cloud(rng, count, 600, 333, opaque);
      for (const int threads : {1, 2}) {
        SCOPED_TRACE(std::to_string(count) + " dots, " + std::to_string(threads) + " threads" +
                     (opaque ? ", opaque" : ""));
        expect_reference_picture(scene, false, threads, kSkipTransmittance,
                                 kSkipTransmittance + kRounding);
        expect_reference_picture(scene, false, threads, 0.0f, kRounding);
      }
      // With a depth plane every tile draws "over" far to near, as the reference; with the
      // orthographic camera the positions and depths may differ by rounding (a float's ulp).
      if (opaque) {
        expect_reference_picture(scene, true, 2, kSkipTransmittance, kRounding, 1e-5f);
      } else {
        expect_reference_picture(scene, true, 2, kSkipTransmittance, 0.0f);
      }
    }
  }
}

// Whether two layers touched the same blocks, with the same pixels there.
::testing::AssertionResult same_layers(const SplatLayer& a, const SplatLayer& b) {
  for (std::size_t k = 0; k < a.min_alpha.size(); ++k) {
    if ((a.min_alpha[k] < 0) != (b.min_alpha[k] < 0))
      return ::testing::AssertionFailure() << "block " << k << " touched in one layer only";
    if (a.min_alpha[k] < 0) continue;  // not written
    const std::size_t row = k / SplatLayer::kBlocks * SplatLayer::kBlock,
                      column = k % SplatLayer::kBlocks * SplatLayer::kBlock;
    for (int r = 0; r < SplatLayer::kBlock; ++r) {
      const std::size_t at = (row + r) * SplatLayer::kStride + column * 4;
      if (std::memcmp(a.pixels.data() + at, b.pixels.data() + at,
                      sizeof(float) * 4 * SplatLayer::kBlock) != 0)
        return ::testing::AssertionFailure() << "block " << k << " differs";
    }
  }
  return ::testing::AssertionSuccess();
}

// A big opaque splat in front hides the small ones behind it: they are skipped, and the layer
// holds the big one alone.
TEST(DotSplats, HiddenSplatsAreSkipped) {
  const CoverageProfile big(12.0f, 2), small(2.0f, 2);
  std::vector<Splat> splats;
  for (int i = 0; i < 50; ++i)  // far to near: the small ones first
    splats.push_back({30.0f + 0.1f * static_cast<float>(i % 7),
                      31.0f - 0.1f * static_cast<float>(i % 5),
                      {0.2f, 0.3f, 0.4f, 1.0f},
                      &small});
  splats.push_back({32.0f, 32.0f, {0.5f, 0.25f, 0.125f, 1.0f}, &big});
  const PixelRect rect{0, 0, 64, 64};
  SplatLayer layer, alone;
  const DrawSplatsUnder kernel = draw_splats_under_kernel();
  EXPECT_EQ(kernel(layer, splats.data(), splats.size(), rect, kSkipTransmittance), 1u);
  EXPECT_EQ(kernel(alone, &splats.back(), 1, rect, kSkipTransmittance), 1u);
  EXPECT_TRUE(same_layers(layer, alone));
  // Without the big one, every small one is drawn: each leaves pixels of its rim translucent.
  SplatLayer behind;
  EXPECT_GT(kernel(behind, splats.data(), splats.size() - 1, rect, kSkipTransmittance), 1u);
}

// The portable and the AVX2 kernels: the same operations in the same order, the same bits.
TEST(DotSplats, PortableKernelGivesTheSameBits) {
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-20.0f, 276.0f), unit(0.0f, 1.0f);
  std::vector<CoverageProfile> profiles;
  for (const float r : {0.5f, 1.25f, 2.5f, 6.0f, 17.0f}) profiles.emplace_back(r, 2);
  std::vector<Splat> splats;
  for (int i = 0; i < 5000; ++i) {
    const float a = i % 3 == 0 ? 1.0f : unit(rng);
    splats.push_back({pos(rng),
                      pos(rng),
                      {a * unit(rng), a * unit(rng), a * unit(rng), a},
                      &profiles[rng() % profiles.size()]});
  }
  const PixelRect rect{0, 0, kDotTile, kDotTile};
  SplatLayer fast, portable;
  const std::size_t drawn =
      draw_splats_under_kernel()(fast, splats.data(), splats.size(), rect, kSkipTransmittance);
  EXPECT_EQ(draw_splats_under_portable()(portable, splats.data(), splats.size(), rect,
                                         kSkipTransmittance),
            drawn);
  EXPECT_TRUE(same_layers(fast, portable));
}

// The "over" kernel (tiles of few coats) against fill_stroke, the reference's rasteriser, splat by
// splat: bit for bit, wide splats included.
TEST(DotSplats, OverKernelIsTheReferenceBitForBit) {
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-20.0f, 276.0f), unit(0.0f, 1.0f);
  std::vector<CoverageProfile> profiles;
  for (const float r : {0.5f, 1.25f, 2.5f, 6.0f, 17.0f}) profiles.emplace_back(r, 2);
  std::vector<Splat> splats;
  for (int i = 0; i < 3000; ++i) {
    const float a = i % 3 == 0 ? 1.0f : unit(rng);
    splats.push_back({pos(rng),
                      pos(rng),
                      {a * unit(rng), a * unit(rng), a * unit(rng), a},
                      &profiles[rng() % profiles.size()]});
  }
  const PixelRect rect{0, 0, kDotTile, kDotTile};
  Framebuffer fast(300, 280), reference(300, 280);
  fast.mark_dirty(0, 0, 300, 280);
  draw_splats_over_kernel()(fast, splats.data(), splats.size(), rect);
  for (const Splat& d : splats) {
    PreparedStroke s;
    s.ax = d.x;
    s.ay = d.y;
    s.c0 = d.color;
    s.reach = d.profile->reach();
    fill_stroke(reference, *d.profile, s, rect, true);
  }
  EXPECT_EQ(std::memcmp(fast.data(), reference.data(), sizeof(float) * 4 * 300 * 280), 0)
      << "largest difference " << max_difference(fast, reference);
}

// A frame with an edge, or with faces, is not dots only: it keeps the sorted list.
TEST(DotSplats, OnlyFramesOfDotsTakeThem) {
  Scene scene = empty_scene(4, 64, 64);
  scene.objects.push_back(turning_hypercube(4, 1, 0.3));
  const FrameRenderer renderer(scene);
  FrameWorkspace w;
  Framebuffer f;
  renderer.render(0, w, f);
  EXPECT_FALSE(w.list.dots_unsorted);
}

}  // namespace
}  // namespace ndr
