// Strokes of one straight colour (raster/stroke_transmittance.h): when the path is taken, and that
// it draws the picture of the ordered path ("over", far to near) within float rounding; and the
// rasteriser's passes (TileScheduler::kPassStrokes strokes at a time), which keep every pixel's
// drawing order.
#include <gtest/gtest.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/raster/raster_kernels.h>
#include <ndrender/raster/stroke_transmittance.h>
#include <ndrender/render/frame_renderer.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "render/test_scenes.h"

namespace ndr {
namespace {

using test::empty_scene;
using test::max_difference;
using test::turning_hypercube;

// An n-cube of one colour, fading with depth, at `width` × `height`: dense enough that its
// tiles pass kMarkTileStrokes (the transmittance path's tiles).
Scene one_colour_cube(int n, int width, int height, float vertex_radius) {
  Scene scene = empty_scene(n, width, height, 1.3, 3.0);
  SceneObject cube = turning_hypercube(n, 8, 0.9);
  cube.style.edge_color = {0.8f, 0.85f, 1.0f};
  cube.style.vertex_color = cube.style.edge_color;
  cube.style.vertex_radius_px = vertex_radius;
  cube.style.edge_width_px = 1.2f;
  cube.style.opacity = 0.3f;
  cube.style.depth_cue = DepthCue::kFade;
  cube.style.depth_cue_strength = 0.6f;
  scene.objects.push_back(std::move(cube));
  scene.image.background = {0.1f, 0.05f, 0.0f};
  return scene;
}

struct StrokePictures {
  Framebuffer fast, ordered;
  std::size_t fast_hidden = 0, ordered_hidden = 0;  // FrameWorkspace::strokes_hidden
};

StrokePictures render_fast_and_ordered(const Scene& scene, int frame, bool with_depth,
                                       int threads) {
  const FrameRenderer fast(scene), ordered(scene, {}, FrameRenderer::FastPaths::kNone);
  EXPECT_TRUE(fast.stroke_transmittance_color().has_value());
  EXPECT_FALSE(ordered.stroke_transmittance_color().has_value());
  StrokePictures p;
  FrameWorkspace w1, w2;
  fast.render(frame, w1, p.fast, with_depth, threads);
  ordered.render(frame, w2, p.ordered, with_depth, threads);
  p.fast_hidden = w1.raster.bins.strokes_hidden;
  p.ordered_hidden = w2.raster.bins.strokes_hidden;
  return p;
}

// A dense n-cube of one colour, 1 px edges fading with depth and no dots, frame 1 of its turn:
// a frame of several passes from n = 15 on.
Scene faded_cube(int n, int width, int height, float opacity) {
  Scene scene = empty_scene(n, width, height, 1.3, 3.0);
  SceneObject cube = turning_hypercube(n, 2, 0.7);
  cube.style.opacity = opacity;
  cube.style.edge_width_px = 1.0f;
  cube.style.vertex_radius_px = 0.0f;
  cube.style.depth_cue = DepthCue::kFade;
  scene.objects.push_back(std::move(cube));
  return scene;
}

// stroke_transmittance.h's bound for n strokes at a pixel: (7n + 4)·2⁻²⁴ per channel.
float layer_bound(int strokes) { return (7.0f * strokes + 4.0f) * std::ldexp(1.0f, -24); }

// Pixels that differ from the background by more than 0.02 in red.
int stroke_pixels(const Framebuffer& fb) {
  int n = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) n += std::abs(fb.at(x, y).r - 0.1f) > 0.02f;
  return n;
}

TEST(StrokeTransmittance, OneColourIsFoundOnlyWhenEveryStrokeHasIt) {
  Scene scene = one_colour_cube(4, 64, 48, 2.0f);
  EXPECT_TRUE(one_stroke_color(scene).has_value());
  // Dots in another colour: the default style's orange vertices.
  scene.objects[0].style.vertex_color = {1.0f, 0.55f, 0.1f};
  EXPECT_FALSE(one_stroke_color(scene).has_value());
  // … unless no dot is drawn.
  scene.objects[0].style.vertex_radius_px = 0.0f;
  ASSERT_TRUE(one_stroke_color(scene).has_value());
  EXPECT_EQ(one_stroke_color(scene)->g, 0.85f);
  // Per-edge colours: one colour is one colour, two are not.
  Scene per_edge = scene;
  per_edge.objects[0].edge_colors.assign(per_edge.objects[0].mesh.edges.size(), {0.2f, 0.4f, 0.6f});
  EXPECT_TRUE(one_stroke_color(per_edge).has_value());
  per_edge.objects[0].edge_colors[3] = {0.2f, 0.4f, 0.7f};
  EXPECT_FALSE(one_stroke_color(per_edge).has_value());
  // A depth cue that changes the colour (kHue), and one that does not (strength 0).
  Scene hue = scene;
  hue.objects[0].style.depth_cue = DepthCue::kHue;
  EXPECT_FALSE(one_stroke_color(hue).has_value());
  hue.objects[0].style.depth_cue_strength = 0.0f;
  EXPECT_TRUE(one_stroke_color(hue).has_value());
  // A second object: the same colour keeps the path, another ends it.
  Scene two = scene;
  two.objects.push_back(two.objects[0]);
  EXPECT_TRUE(one_stroke_color(two).has_value());
  two.objects[1].style.edge_color = {1.0f, 1.0f, 1.0f};
  EXPECT_FALSE(one_stroke_color(two).has_value());
}

TEST(StrokeTransmittance, ManyStrokesOfOneColourMatchTheOrderedPicture) {
  // The 8-cube: 1 024 edges and 256 dots, so no pixel has more than 1 280 strokes.
  for (const int threads : {1, 2}) {
    for (const int frame : {0, 5}) {
      const Scene scene = one_colour_cube(8, 300, 200, 1.5f);
      const StrokePictures p = render_fast_and_ordered(scene, frame, false, threads);
      const float worst = max_difference(p.fast, p.ordered);
      std::printf("threads %d, frame %d: worst channel difference %.3g (bound %.3g)\n", threads,
                  frame, worst, layer_bound(1280));
      EXPECT_LE(worst, layer_bound(1280));
      // The strokes are drawn, and pile up: a fifth of the picture is covered, and the middle is
      // far brighter than one stroke (opacity 0.3) could make it.
      EXPECT_GT(stroke_pixels(p.fast), 300 * 200 / 5);
      EXPECT_GT(p.fast.at(150, 100).a, 0.9f);
    }
  }
}

// The bits of every pixel (colour channels), for a bit-for-bit comparison.
int differing_pixels(const Framebuffer& a, const Framebuffer& b) {
  int n = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Rgba p = a.at(x, y), q = b.at(x, y);
      n += std::memcmp(&p, &q, sizeof p) != 0;
    }
  }
  return n;
}

TEST(StrokeTransmittance, Avx2AndPortableKernelsDrawTheSameBits) {
  // The AVX2 runs (eight lanes, a gather, masked ends) and the portable ones (four lanes, scalar
  // ends) compute every factor by the same operations in the same order: the same picture, bit
  // for bit, for strokes of every slope and length, with a fading alpha along them.
  const RasterKernels* avx2 = avx2_raster_kernels();
  if (!avx2) GTEST_SKIP() << "this build or CPU has no AVX2: only the portable kernels run here";
  for (const int frame : {0, 3}) {
    const Scene scene = one_colour_cube(8, 300, 200, 1.5f);
    const FrameRenderer portable(scene, {}, FrameRenderer::FastPaths::kAll,
                                 &portable_raster_kernels());
    const FrameRenderer wide(scene, {}, FrameRenderer::FastPaths::kAll, avx2);
    ASSERT_TRUE(portable.stroke_transmittance_color().has_value());
    FrameWorkspace w1, w2;
    Framebuffer base, with_avx2;
    portable.render(frame, w1, base, false, 1);
    wide.render(frame, w2, with_avx2, false, 1);
    EXPECT_GT(stroke_pixels(base), 300 * 200 / 5);  // the comparison is about many strokes
    EXPECT_EQ(differing_pixels(base, with_avx2), 0) << "frame " << frame;
  }
}

TEST(StrokeTransmittance, DepthPlaneKeepsTheOrderedTilesAndTheNearestDepth) {
  // With a depth plane the tiles draw "over" (the plane needs each stroke's depth), but the draw
  // list is left in scene order: the colours agree within rounding, the depths exactly (a
  // minimum does not depend on the order).
  const Scene scene = one_colour_cube(7, 200, 150, 0.0f);
  const StrokePictures p = render_fast_and_ordered(scene, 3, true, 1);
  EXPECT_LE(max_difference(p.fast, p.ordered), layer_bound(448));
  ASSERT_TRUE(p.fast.has_depth() && p.ordered.has_depth());
  int differing_depths = 0;
  for (int y = 0; y < 150; ++y)
    for (int x = 0; x < 200; ++x)
      differing_depths += p.fast.depth_row(y)[x] != p.ordered.depth_row(y)[x];
  EXPECT_EQ(differing_depths, 0);
}

TEST(StrokeTransmittance, TrailsOfAnotherColourStayUnderTheStrokes) {
  // Trails are drawn before every stroke, in their own colour, and stay under them either way.
  Scene scene = one_colour_cube(6, 200, 150, 0.0f);
  scene.animation.frame_count = 8;
  Trail trail;
  trail.vertices = {0, 5, 17, 40};
  trail.color = {1.0f, 0.2f, 0.1f};
  trail.dot_radius_px = 3.0f;
  scene.objects[0].trails.push_back(trail);
  const StrokePictures p = render_fast_and_ordered(scene, 7, false, 1);
  EXPECT_LE(max_difference(p.fast, p.ordered), layer_bound(192 + 8 * 4));
}

TEST(StrokeTransmittance, OpaqueBlocksCoverOnlyStrokesInsideThem) {
  // A 64 × 40 tile at (64, 32) of a 160 × 96 picture; the pixels x < 100 of it are opaque
  // (T = 2⁻¹² · 2⁻¹³ = 2⁻²⁵ from its two factors, below 2⁻²⁴; neither factor alone is), except one
  // pixel at (70, 50) at T = 2⁻¹⁰ · 2⁻¹³ = 2⁻²³.
  const int width = 160, height = 96;
  const PixelRect tile{64, 32, 128, 72};
  std::vector<float> rows(64 * 40, 1.0f), columns(rows);
  const TransmittancePlanes planes{rows.data(), columns.data(), tile};
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < 100; ++x) {
      planes.row_factor(x, y) = 0x1p-12f;
      planes.column_factor(x, y) = 0x1p-13f;
    }
  }
  planes.row_factor(70, 50) = 0x1p-10f;
  OpaqueBlocks blocks(tile);
  const CoverageProfile profile(0.5f, 2);  // reach 1.5 px
  const auto stroke = [&](double x0, double y0, double x1, double y1) {
    return *prepare_stroke(width, height, profile, {x0, y0, {1, 1, 1, 1}, 0},
                           {x1, y1, {1, 1, 1, 1}, 0});
  };
  EXPECT_FALSE(blocks.covers(stroke(80, 40, 90, 45)));  // nothing scanned yet
  blocks.scan(planes);
  // Blocks of 8 × 8 from x = 64: 64–71 holds the one clear pixel (rows 48–55), 72–79, 80–87 and
  // 88–95 are opaque; 96–103 is not (x ≥ 100 are clear).
  EXPECT_TRUE(blocks.covers(stroke(80, 40, 90, 45)));
  EXPECT_TRUE(blocks.covers(stroke(75, 60, 93, 70)));
  EXPECT_FALSE(blocks.covers(stroke(80, 40, 95, 45)));  // reaches x = 96 with its cap
  EXPECT_FALSE(blocks.covers(stroke(66, 50, 80, 50)));  // the block of the clear pixel
  EXPECT_TRUE(blocks.covers(stroke(66, 36, 80, 40)));   // the block above it is opaque
  EXPECT_TRUE(blocks.covers(stroke(10, 10, 30, 20)));   // outside the tile: nothing to draw there
  EXPECT_FALSE(blocks.covers(stroke(30, 50, 90, 50)));  // enters from the left, crossing x = 64–71
}

TEST(StrokeTransmittance, OpaqueBlockMapGathersTilesAndCoversBoxesInsideThem) {
  // Two 64 × 64 tiles side by side of a 128 × 70 picture, opaque in x 40 … 87 (blocks 5 … 10)
  // for y < 32 (block rows 0 … 3); the second tile's corner is at x = 64, block 8.
  const int width = 128, height = 70;
  const PixelRect left{0, 0, 64, 64}, right{64, 0, 128, 64};
  OpaqueBlockMap map;
  map.reset(width, height);
  EXPECT_FALSE(map.covers(50, 10, 60, 12, 1.5));  // nothing opaque yet
  for (const PixelRect& tile : {left, right}) {
    std::vector<float> rows(64 * 64, 1.0f), columns(rows);
    const TransmittancePlanes planes{rows.data(), columns.data(), tile};
    for (int y = 0; y < 32; ++y)
      for (int x = std::max(40, tile.x0); x < std::min(88, tile.x1); ++x)
        planes.row_factor(x, y) = 0x1p-25f;
    OpaqueBlocks blocks(tile);
    blocks.scan(planes);
    map.add(blocks);
  }
  // Pixels whose centres lie within 1.5 px of the box: x 47 … 80 and y 8 … 21 for this one.
  EXPECT_TRUE(map.covers(48.5, 9.5, 80.5, 20.5, 1.5));    // across the two tiles
  EXPECT_TRUE(map.covers(41.5, 1.5, 86.5, 30.5, 1.5));    // the whole opaque part, just inside
  EXPECT_FALSE(map.covers(41.0, 1.5, 86.5, 30.5, 1.5));   // reaches pixel 39 on the left
  EXPECT_FALSE(map.covers(48.5, 9.5, 80.5, 31.0, 1.5));   // reaches row 32 below
  EXPECT_FALSE(map.covers(-500, -500, -400, -400, 1.5));  // nothing in the picture to say of
  map.reset(width, height);
  EXPECT_FALSE(map.covers(48.5, 9.5, 80.5, 20.5, 1.5));  // reset: nothing opaque
}

TEST(StrokeTransmittance, ScanlinesInOpaqueBlocksAreSkipped) {
  // fill_stroke_transmittance trusts the masks it is given: a scanline whose pixels all lie in
  // blocks marked opaque keeps its factors (here 1, so that skipped rows show); the others are
  // drawn as without masks.
  const PixelRect tile{0, 0, 64, 64};
  const CoverageProfile profile(0.5f, 2);
  const auto stroke = [&](double x0, double y0, double x1, double y1) {
    return *prepare_stroke(64, 64, profile, {x0, y0, {1, 1, 1, 0.5f}, 0},
                           {x1, y1, {1, 1, 1, 0.5f}, 0});
  };
  const auto drawn = [](const std::vector<float>& factors, int first, int last, int length) {
    // Whether some factor of lines first … last (rows of `length` floats) is below 1.
    for (int j = first; j <= last; ++j)
      for (int i = 0; i < length; ++i)
        if (factors[std::size_t(j) * length + i] < 1.0f) return true;
    return false;
  };
  std::uint64_t rows_mask[8] = {}, columns_mask[8] = {};
  rows_mask[1] = 0xff;     // block row 1 (y 8 … 15): every block opaque
  columns_mask[3] = 0x0f;  // block column 3 (x 24 … 31): y 0 … 31 only
  const OpaqueMasks masks{rows_mask, columns_mask};
  for (const bool masked : {false, true}) {
    std::vector<float> rows(64 * 64, 1.0f), columns(rows);
    const TransmittancePlanes planes{rows.data(), columns.data(), tile};
    // Shallow, rows 4 … 20: rows 8 … 15 lie wholly in block row 1.
    fill_stroke_transmittance(planes, profile, stroke(4, 6, 60, 18),
                              masked ? masks : OpaqueMasks{});
    EXPECT_EQ(drawn(rows, 8, 15, 64), !masked);
    EXPECT_TRUE(drawn(rows, 4, 7, 64));
    EXPECT_TRUE(drawn(rows, 16, 20, 64));
    // Steep, x 26 … 29 (columns of the transposed factor), from y 2 to 60: its columns leave
    // y < 32, so none is skipped; one ending at y = 28 is.
    fill_stroke_transmittance(planes, profile, stroke(28, 2, 27.5, 60),
                              masked ? masks : OpaqueMasks{});
    EXPECT_TRUE(drawn(columns, 26, 29, 64));
    std::vector<float> short_columns(64 * 64, 1.0f);
    const TransmittancePlanes short_planes{rows.data(), short_columns.data(), tile};
    fill_stroke_transmittance(short_planes, profile, stroke(28, 3, 27.5, 28),
                              masked ? masks : OpaqueMasks{});
    EXPECT_EQ(drawn(short_columns, 24, 31, 64), !masked);
  }
}

TEST(StrokeTransmittance, TransmittanceCarriedThroughPassesMatchesTheOrderedPicture) {
  // The 16-cube of one colour over six tiles: four passes, each tile carrying its transmittance
  // and opaque blocks from pass to pass and compositing once, binning skipping the strokes whose
  // pixels were all opaque two passes before. Dense enough that the middle is opaque to float
  // rounding long before its last stroke (so strokes are skipped), the picture must still be the
  // ordered path's: within 10⁻³ (a quarter of an 8-bit step; the worst-case bound is loose for
  // 10⁴ layers a pixel, and a pass lost or composited twice would differ by far more).
  static_assert(16 * (1u << 15) == 4 * TileScheduler::kPassStrokes);
  const StrokePictures p = render_fast_and_ordered(faded_cube(16, 600, 400, 0.5f), 1, false, 2);
  const float worst = max_difference(p.fast, p.ordered);
  std::printf("16-cube over six tiles: worst channel difference %.3g, %zu strokes skipped\n", worst,
              p.fast_hidden);
  EXPECT_LE(worst, 1e-3f);
  EXPECT_GT(p.fast_hidden, 1000u);  // the opaque middle was skipped
  EXPECT_EQ(p.ordered_hidden, 0u);  // the ordered path skips nothing
  EXPECT_GT(p.fast.at(300, 200).a, 0.999f);
}

TEST(FrameRenderer, DealtDrawListHoldsEveryItemOnce) {
  // A draw list in scene order of more than one pass is dealt out in blocks: every item still
  // has exactly one position.
  Scene scene = empty_scene(16, 64, 48, 1.3, 3.0);
  SceneObject cube = turning_hypercube(16, 2, 0.7);
  cube.style.vertex_radius_px = 1.0f;
  cube.style.vertex_color = cube.style.edge_color;
  scene.objects.push_back(std::move(cube));
  const FrameRenderer renderer(scene);
  ASSERT_TRUE(renderer.stroke_transmittance_color().has_value());
  FrameWorkspace workspace;
  renderer.project(0, workspace, FrameRenderer::DrawOrder::kAny);
  ASSERT_TRUE(workspace.list.scene_order);
  const std::size_t count = workspace.list.size();
  ASSERT_EQ(count, 16u * (1u << 15) + (1u << 16));
  std::vector<char> seen(count, 0);
  std::size_t moved = 0;
  for (std::size_t pos = 0; pos < count; ++pos) {
    const std::uint32_t item = workspace.list.item(pos);
    ASSERT_LT(item, count);
    ASSERT_EQ(seen[item]++, 0) << "item " << item << " at position " << pos;
    moved += item != pos;
  }
  EXPECT_GT(moved, count / 2);  // dealt, not left in scene order
}

// Every stroke of the draw list drawn whole over one framebuffer, in order: the picture the tiles
// and passes must reproduce (tile_scheduler.h).
Framebuffer drawn_in_order(const FrameRenderer& renderer, int frame) {
  FrameWorkspace workspace;
  Framebuffer fb(renderer.scene().image.width, renderer.scene().image.height, false,
                 renderer.background());
  renderer.project(frame, workspace);
  workspace.list.for_each_stroke(
      [&](DrawList::StrokeKind, std::size_t, const StrokeEnd& a, const StrokeEnd& b,
          const CoverageProfile& profile) { draw_stroke(fb, profile, a, b); });
  return fb;
}

TEST(FrameRenderer, PassesOfStrokesKeepEveryPixelsDrawingOrder) {
  // The 17-cube: 1 114 112 edges and 131 072 dots in two colours (the ordered path, sorted by
  // depth), more than kPreparedLimit, so the frame is binned and drawn in ten passes — on one
  // thread and on two (where each pass is binned by two workers). One tile (96 × 64 px), so the
  // tile's clip is the whole picture, as draw_stroke's: the pixels must agree to the bit.
  static_assert(TileScheduler::kPassStrokes < 17 * (1u << 16));
  Scene scene = empty_scene(17, 96, 64, 1.3, 3.0);
  SceneObject cube = turning_hypercube(17, 2, 0.7);
  cube.style.opacity = 0.02f;
  cube.style.edge_width_px = 1.0f;
  cube.style.vertex_radius_px = 1.0f;
  scene.objects.push_back(std::move(cube));
  const FrameRenderer renderer(scene);
  ASSERT_FALSE(renderer.stroke_transmittance_color().has_value());
  const Framebuffer reference = drawn_in_order(renderer, 1);
  for (const int threads : {1, 2}) {
    FrameWorkspace workspace;
    Framebuffer fb;
    renderer.render(1, workspace, fb, false, threads);
    EXPECT_EQ(max_difference(fb, reference), 0.0f) << threads << " threads";
  }
  EXPECT_GT(reference.at(48, 32).a, 0.9f);  // thousands of strokes reached the middle
}

TEST(StrokeTransmittance, PassesOfOneColourComposeOverEachOther) {
  // The same 17-cube in one colour: nine passes of the transmittance path, dealt out in blocks,
  // their factors carried from pass to pass in the one tile. The worst-case bound is loose for 10⁵
  // layers a pixel; the rounding errors of the two paths are far smaller in practice, and a pass
  // lost or composited twice would differ by far more than 10⁻³ (a quarter of an 8-bit step).
  const StrokePictures p = render_fast_and_ordered(faded_cube(17, 96, 64, 0.002f), 1, false, 2);
  const float worst = max_difference(p.fast, p.ordered);
  std::printf("17-cube: worst channel difference %.3g\n", worst);
  EXPECT_LE(worst, 1e-3f);
  EXPECT_GT(p.fast.at(48, 32).a, 0.5f);
}

}  // namespace
}  // namespace ndr
