// The framebuffer's dirty set (framebuffer.h): every pixel outside it is the background. A stroke
// marks every pixel it changes; restoring writes only the dirty pixels and only inside its
// rectangle; a new background makes every pixel dirty; and a frame rendered into a framebuffer
// that held another frame (another pose, background, depth plane, thread count, faces, overlay)
// is the same, bit for bit, as the frame rendered into a fresh one.
#include <gtest/gtest.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/raster/coverage_profile.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/render/render_animation.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <random>
#include <string>

#include "render/test_scenes.h"

namespace ndr {
namespace {

constexpr Rgba kGrey{0.1f, 0.2f, 0.3f, 1.0f};

// Whether a and b hold the same floats, bit for bit, in colour and depth.
::testing::AssertionResult same_bits(const Framebuffer& a, const Framebuffer& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.has_depth() != b.has_depth())
    return ::testing::AssertionFailure() << "the sizes differ";
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (std::memcmp(a.pixel(x, y), b.pixel(x, y), 4 * sizeof(float)) != 0)
        return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") differs";
      if (a.has_depth() && std::memcmp(a.depth_row(y) + x, b.depth_row(y) + x, sizeof(float)) != 0)
        return ::testing::AssertionFailure() << "depth (" << x << ", " << y << ") differs";
    }
  }
  return ::testing::AssertionSuccess();
}

bool is(const Framebuffer& fb, int x, int y, const Rgba& c) {
  return std::memcmp(fb.pixel(x, y), &c, sizeof c) == 0;
}

TEST(FramebufferDirtySet, ConstructionFillsOnceAndLeavesNothingDirty) {
  const Framebuffer black(70, 9, true);
  const Framebuffer grey(70, 9, true, kGrey);
  EXPECT_EQ(black.dirty_pixels(), 0u);
  EXPECT_EQ(grey.dirty_pixels(), 0u);
  for (int y = 0; y < 9; ++y) {
    for (int x = 0; x < 70; ++x) {
      ASSERT_TRUE(is(black, x, y, Rgba{}) && is(grey, x, y, kGrey)) << x << "," << y;
      ASSERT_TRUE(std::isinf(grey.depth_row(y)[x]));
    }
  }
  EXPECT_TRUE(grey.clean_pixels_are_background());
}

TEST(FramebufferDirtySet, TheInvariantCheckSeesAnUnmarkedWrite) {
  // The check that guards every other test here (and set_background in debug builds) can fail.
  Framebuffer fb(40, 40, true, kGrey);
  fb.pixel(37, 2)[1] = 0.5f;
  EXPECT_FALSE(fb.clean_pixels_are_background());
  fb.mark_dirty(37, 2, 38, 3);
  EXPECT_TRUE(fb.clean_pixels_are_background());
  fb.depth_row(39)[0] = 1.0f;
  EXPECT_FALSE(fb.clean_pixels_are_background());
}

TEST(FramebufferDirtySet, RestoreWritesOnlyInsideItsRectangle) {
  // Cells are 32 columns × 4 rows; the marks and the partial restores cut through them.
  Framebuffer fb(100, 20, true, kGrey);
  const Rgba red{1, 0, 0, 1};
  fb.mark_dirty(10, 3, 90, 13);
  for (int y = 3; y < 13; ++y) {
    for (int x = 10; x < 90; ++x) {
      std::memcpy(fb.pixel(x, y), &red, sizeof red);
      fb.depth_row(y)[x] = 2.0f;
    }
  }
  EXPECT_TRUE(fb.clean_pixels_are_background());
  fb.restore(20, 5, 50, 11);
  for (int y = 3; y < 13; ++y) {
    for (int x = 10; x < 90; ++x) {
      const bool inside = x >= 20 && x < 50 && y >= 5 && y < 11;
      ASSERT_TRUE(is(fb, x, y, inside ? kGrey : red)) << x << "," << y;
      ASSERT_EQ(fb.depth_row(y)[x], inside ? INFINITY : 2.0f) << x << "," << y;
    }
  }
  // Partly restored cells stay dirty (a superset of what still differs), so the invariant holds.
  EXPECT_TRUE(fb.is_dirty(25, 5));
  EXPECT_TRUE(fb.clean_pixels_are_background());
  fb.restore(0, 0, 100, 20);
  EXPECT_EQ(fb.dirty_pixels(), 0u);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 100; ++x) ASSERT_TRUE(is(fb, x, y, kGrey)) << x << "," << y;
}

TEST(FramebufferDirtySet, ANewBackgroundMakesEveryPixelDirty) {
  Framebuffer fb(67, 13, false, kGrey);
  fb.set_background(kGrey);  // the same bits: nothing to do
  EXPECT_EQ(fb.dirty_pixels(), 0u);
  const Rgba blue{0, 0, 0.5f, 0.5f};
  fb.set_background(blue);
  EXPECT_EQ(fb.dirty_pixels(), 67u * 13u);
  EXPECT_TRUE(fb.clean_pixels_are_background());
  fb.clear(blue);
  EXPECT_EQ(fb.dirty_pixels(), 0u);
  for (int y = 0; y < 13; ++y)
    for (int x = 0; x < 67; ++x) ASSERT_TRUE(is(fb, x, y, blue)) << x << "," << y;
}

TEST(FramebufferDirtySet, EveryPixelAStrokeChangesIsMarked) {
  // Random strokes of every width, quality, slope and length (dots, sub-pixel, long, far
  // outside), whole and clipped to tiles: after each, every pixel outside the dirty set still
  // holds the background, bit for bit, colour and depth.
  std::mt19937 random(16);
  std::uniform_real_distribution<double> coordinate(-40.0, 170.0), unit(0.0, 1.0);
  Framebuffer fb(131, 97, true, kGrey);
  for (int k = 0; k < 400; ++k) {
    const CoverageProfile profile(static_cast<float>(0.05 + 6 * unit(random) * unit(random)),
                                  k % 4);
    const double x = coordinate(random), y = coordinate(random);
    // A fifth are dots, a fifth sub-pixel segments, a fifth axis-aligned.
    const double length = k % 5 == 0 ? 0.0 : k % 5 == 1 ? 0.7 * unit(random) : 200 * unit(random);
    const double angle = k % 5 == 2 ? (k % 2) * M_PI / 2 : 2 * M_PI * unit(random);
    const Rgba color{0.5f, 0.25f, 0.75f, static_cast<float>(0.2 + 0.8 * unit(random))};
    const StrokeEnd a{x, y, color, static_cast<float>(unit(random))};
    const StrokeEnd b{x + length * std::cos(angle), y + length * std::sin(angle), color,
                      static_cast<float>(unit(random))};
    if (k % 2 == 0) {
      draw_stroke(fb, profile, a, b);
    } else if (const auto s = prepare_stroke(fb.width(), fb.height(), profile, a, b)) {
      for (int ty = 0; ty < fb.height(); ty += 32)
        for (int tx = 0; tx < fb.width(); tx += 32)
          fill_stroke(fb, profile, *s,
                      {tx, ty, std::min(fb.width(), tx + 32), std::min(fb.height(), ty + 32)});
    }
    ASSERT_TRUE(fb.clean_pixels_are_background()) << "stroke " << k;
    if (k % 50 == 49) fb.clear(kGrey);
  }
  // The strokes drew something, and the dirty set is far from the whole frame after a few.
  fb.clear(kGrey);
  draw_stroke(fb, CoverageProfile(0.75f, 2), {10, 10, {1, 1, 1, 1}, 0}, {120, 80, {1, 1, 1, 1}, 0});
  EXPECT_GT(fb.dirty_pixels(), 100u);
  EXPECT_LT(fb.dirty_pixels(), 131u * 97u / 4);
}

// Frame `first` of `before` and then frame `second` of `after` into one framebuffer, against
// frame `second` of `after` into a fresh one.
void expect_reuse_is_invisible(const Scene& before, int first, const Scene& after, int second,
                               bool with_depth, int threads_first, int threads_second) {
  const FrameRenderer renderer_before(before), renderer_after(after);
  FrameWorkspace workspace;
  Framebuffer reused;
  renderer_before.render(first, workspace, reused, with_depth, threads_first);
  renderer_after.render(second, workspace, reused, with_depth, threads_second);
  const Framebuffer fresh = test::render(after, second, with_depth, 1);
  EXPECT_TRUE(same_bits(reused, fresh));
  EXPECT_TRUE(reused.clean_pixels_are_background());
}

// A turning 5-cube with trails on a grey background: its edges sweep over pixels that the next
// frame leaves empty.
Scene trailing_cube(int width, int height) {
  Scene scene = test::empty_scene(5, width, height);
  scene.image.background = {0.1f, 0.2f, 0.3f};
  scene.animation.frame_count = 8;
  SceneObject cube = test::turning_hypercube(5, 8, 1.3);
  Trail trail;
  trail.vertices = {0, 5};
  trail.every = 1;
  trail.length = 8;
  trail.dot_radius_px = 2.5f;
  trail.color = {1, 1, 1};
  cube.trails = {trail};
  scene.objects.push_back(std::move(cube));
  return scene;
}

TEST(FramebufferDirtySet, AFrameOverAnotherIsTheFrameAlone) {
  // 300×200: two tiles of FrameRenderer::kTile (256 px), the second partial.
  const Scene scene = trailing_cube(300, 200);
  for (const bool depth : {false, true}) {
    SCOPED_TRACE(depth ? "with depth" : "without depth");
    expect_reuse_is_invisible(scene, 0, scene, 7, depth, 1, 1);
    expect_reuse_is_invisible(scene, 7, scene, 3, depth, 3, 1);  // tiles on three threads
    expect_reuse_is_invisible(scene, 2, scene, 5, depth, 1, 3);
  }
}

TEST(FramebufferDirtySet, FramesInFlightOnSeveralThreadsKeepTheirOwnDirtySets) {
  // render_animation with two frames in flight: each worker reuses its own framebuffer for every
  // other frame, in the order the workers take them; each frame is the frame alone.
  const Scene scene = trailing_cube(400, 300);  // few enough strokes a tile to mark each
  RenderOptions options;
  options.output_dir = ".";  // not written: write_files is false
  options.write_files = false;
  options.frames = {0, 7, 1, 6, 2, 5, 3, 4};
  options.threads = 2;
  std::mutex mutex;
  std::map<std::size_t, Framebuffer> frames;
  options.on_frame = [&](std::size_t i, const Framebuffer& framebuffer) {
    std::lock_guard lock(mutex);
    frames.emplace(i, framebuffer);
  };
  ASSERT_EQ(plan_render_threads(scene, options).frames_in_flight, 2);
  render_animation(scene, options);
  ASSERT_EQ(frames.size(), options.frames.size());
  for (const auto& [i, framebuffer] : frames) {
    EXPECT_TRUE(same_bits(framebuffer, test::render(scene, options.frames[i]))) << "frame " << i;
  }
}

TEST(FramebufferDirtySet, ABackgroundChangeRepaintsEveryPixel) {
  const Scene grey = trailing_cube(300, 200);
  Scene red = grey;
  red.image.background = {0.9f, 0.1f, 0.1f};
  red.image.background_alpha = 0.5f;
  expect_reuse_is_invisible(grey, 3, red, 3, true, 1, 1);
  expect_reuse_is_invisible(red, 3, grey, 6, false, 1, 3);
}

TEST(FramebufferDirtySet, TilesWithManyStrokesAndFacesReuseCleanly) {
  // A dense 9-cube: its tiles pass FrameRenderer::kMarkTileStrokes and are marked whole.
  Scene dense = test::empty_scene(9, 260, 140);
  dense.animation.frame_count = 4;
  dense.objects.push_back(test::turning_hypercube(9, 4, 0.9));
  expect_reuse_is_invisible(dense, 0, dense, 3, true, 1, 1);
  // Faces go through the A-buffer, tile by tile.
  Scene faced = test::empty_scene(4, 240, 180);
  SceneObject cube = test::turning_hypercube(4, 10, 0.7);
  build_polytope_faces(cube.mesh, FacedShape::kHypercube, false);
  cube.style.face_opacity = 0.45f;
  faced.objects.push_back(std::move(cube));
  faced.animation.frame_count = 10;
  expect_reuse_is_invisible(faced, 1, faced, 8, true, 1, 2);
  // A frame with faces, then one of the dense cube without, and back.
  Scene dense_same_size = dense;
  dense_same_size.image = faced.image;
  expect_reuse_is_invisible(faced, 1, dense_same_size, 2, false, 1, 1);
  expect_reuse_is_invisible(dense_same_size, 2, faced, 4, false, 1, 1);
}

TEST(FramebufferDirtySet, AnOverlayIsRestoredLikeAStroke) {
  const std::string text = R"({"dim": 4, "image": {"width": 320, "height": 240},
    "animation": {"frames": 6},
    "overlay": {"font_size": 14, "title": {"text": "Dirty set", "anchor": "top-left"}},
    "objects": [{"name": "cube", "shape": "hypercube", "keys":
      [{"frame": 0, "rotations": [[0, 3, 20]]}, {"frame": 5, "rotations": [[0, 3, 80]]}]}]})";
  const Scene titled = build_scene(parse_scene(text, "framebuffer_test.json"));
  ASSERT_TRUE(titled.has_overlay());
  Scene untitled = titled;
  untitled.overlay = {};
  expect_reuse_is_invisible(titled, 0, untitled, 5, false, 1, 1);
  expect_reuse_is_invisible(untitled, 5, titled, 2, false, 1, 1);
}

}  // namespace
}  // namespace ndr
