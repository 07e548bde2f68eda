// The dot splats (raster/dot_splats.h) against the reference: a frame of dots only drawn through
// them must be the reference's picture (FastPaths::kNone: the sorted draw list, every dot a
// generic stroke, OrderedCompositor) bit for bit — bound 0, since every splat is drawn with the
// reference's own float operations in the same per-pixel order. Random clouds (seed printed):
// several objects, per-vertex colours and radii (some past the fast kernels' reach), depth cue,
// equal depths (ties keep scene order), dots across tile borders and off the picture, sparse
// and dense tiles, one and two threads, with and without a depth plane.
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

// A random cloud of `count` dots in 4-D over a width × height picture.
Scene random_cloud(std::mt19937& rng, int count, int width, int height) {
  Scene scene = empty_scene(4, width, height);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int o = 0; o < 3; ++o) {
    SceneObject object;
    object.name = "cloud" + std::to_string(o);
    const int n = o == 2 ? 40 : count;  // the last one sparse
    object.mesh.vertices.resize(4, n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 4; ++k) object.mesh.vertices(k, i) = u(rng);
      // Some exact ties in depth (the removed coordinates) with earlier points.
      if (i > 10 && i % 7 == 0)
        object.mesh.vertices.col(i).tail(2) = object.mesh.vertices.col(i - 5).tail(2);
      // Some far outside the picture.
      if (i % 97 == 0) object.mesh.vertices(0, i) = 40.0;
    }
    object.style.vertex_radius_px = 1.0f + 1.5f * static_cast<float>(o);
    object.style.opacity = 0.4f + 0.3f * static_cast<float>(o);
    object.style.depth_cue = o == 0 ? DepthCue::kFade : DepthCue::kHue;
    for (int i = 0; i < n; ++i) {
      object.vertex_colors.push_back({unit(rng), unit(rng), unit(rng)});
      // Radii from 0.25 to 20 px: the largest past the fast kernels' reach.
      if (o == 1) {
        const float r = SceneObject::kVertexRadiusStep * static_cast<float>(1 + rng() % 80);
        object.vertex_radii_px.push_back(r);
      }
    }
    scene.objects.push_back(std::move(object));
  }
  return scene;
}

void expect_reference_picture(const Scene& scene, bool depth, int threads) {
  const FrameRenderer fast(scene), reference(scene, {}, FrameRenderer::FastPaths::kNone);
  FrameWorkspace wf, wr;
  Framebuffer ff, fr;
  // Twice into the same framebuffers: the second frame restores what the first drew.
  for (int pass = 0; pass < 2; ++pass) {
    fast.render(0, wf, ff, depth, threads);
    reference.render(0, wr, fr, depth, 1);
    ASSERT_TRUE(wf.list.dots_unsorted);
    ASSERT_FALSE(wr.list.dots_unsorted);
    EXPECT_EQ(std::memcmp(ff.data(), fr.data(), sizeof(float) * 4 * ff.width() * ff.height()), 0)
        << "largest difference " << max_difference(ff, fr);
    if (depth)
      EXPECT_EQ(
          std::memcmp(ff.depth_data(), fr.depth_data(), sizeof(float) * ff.width() * ff.height()),
          0);
  }
}

TEST(DotSplats, RandomCloudsAreTheReferencePictureBitForBit) {
  const unsigned seed = std::random_device{}();
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  for (const int count : {300, 20000}) {  // sparse tiles (marked dot by dot), dense tiles
    const Scene scene = random_cloud(rng, count, 600, 333);
    for (const int threads : {1, 2}) {
      SCOPED_TRACE(std::to_string(count) + " dots, " + std::to_string(threads) + " threads");
      expect_reference_picture(scene, false, threads);
    }
    expect_reference_picture(scene, true, 2);
  }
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
