// Strokes of one straight colour (render/stroke_transmittance.h): when the path is taken, and that
// it draws the picture of the ordered path ("over", far to near) within float rounding; and the
// rasteriser's passes (FrameRenderer::kPreparedLimit strokes at a time), which keep every pixel's
// drawing order.
#include "render/stroke_transmittance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "render/frame_renderer.h"
#include "render/line_rasterizer.h"
#include "test_scenes.h"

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
  return p;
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

// Sets the rasteriser's instruction set for one scope (line_rasterizer.h), and back.
class ScopedRasterIsa {
 public:
  explicit ScopedRasterIsa(RasterIsa isa) : before_(raster_isa()), set_(set_raster_isa(isa)) {}
  ~ScopedRasterIsa() { set_raster_isa(before_); }
  bool set() const { return set_; }

 private:
  RasterIsa before_;
  bool set_;
};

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

TEST(StrokeTransmittance, Avx2AndBaselineDrawTheSameBits) {
  // The AVX2 runs (eight lanes, a gather, masked ends) and the baseline's (four lanes, scalar
  // ends) compute every factor by the same operations in the same order: the same picture, bit
  // for bit, for strokes of every slope and length, with a fading alpha along them.
  ScopedRasterIsa baseline(RasterIsa::kBaseline);
  ASSERT_TRUE(baseline.set());
  for (const int frame : {0, 3}) {
    const Scene scene = one_colour_cube(8, 300, 200, 1.5f);
    const FrameRenderer renderer(scene);
    ASSERT_TRUE(renderer.stroke_transmittance_color().has_value());
    FrameWorkspace w1, w2;
    Framebuffer base, avx2;
    renderer.render(frame, w1, base, false, 1);
    {
      ScopedRasterIsa wide(RasterIsa::kAvx2);
      if (!wide.set()) GTEST_SKIP() << "this CPU has no AVX2: only the baseline runs here";
      EXPECT_EQ(raster_isa(), RasterIsa::kAvx2);
      renderer.render(frame, w2, avx2, false, 1);
    }
    EXPECT_EQ(raster_isa(), RasterIsa::kBaseline);
    EXPECT_GT(stroke_pixels(base), 300 * 200 / 5);  // the comparison is about many strokes
    EXPECT_EQ(differing_pixels(base, avx2), 0) << "frame " << frame;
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

// Every stroke of the draw list drawn whole over one framebuffer, in order: the picture the tiles
// and passes must reproduce (frame_renderer.h).
Framebuffer drawn_in_order(const FrameRenderer& renderer, int frame) {
  FrameWorkspace workspace;
  Framebuffer fb(renderer.scene().image.width, renderer.scene().image.height, false,
                 renderer.background());
  renderer.project(frame, workspace);
  renderer.for_each_stroke(
      frame, workspace,
      [&](FrameRenderer::StrokeKind, std::size_t, const StrokeEnd& a, const StrokeEnd& b,
          const CoverageProfile& profile) { draw_stroke(fb, profile, a, b); });
  return fb;
}

TEST(FrameRenderer, PassesOfStrokesKeepEveryPixelsDrawingOrder) {
  // The 17-cube: 1 114 112 edges and 131 072 dots in two colours (the ordered path, sorted by
  // depth), more than kPreparedLimit, so the frame is binned and drawn in two passes — on one
  // thread and on two (where each pass is binned by two workers). One tile (96 × 64 px), so the
  // tile's clip is the whole picture, as draw_stroke's: the pixels must agree to the bit.
  static_assert(FrameRenderer::kPreparedLimit < 17 * (1u << 16));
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
  // The same 17-cube in one colour: two passes of the transmittance path, the second composited
  // over the first. The worst-case bound is loose for 10⁵ layers a pixel; the rounding errors of
  // the two paths are far smaller in practice, and a pass lost or composited under the other
  // would differ by far more than 10⁻³ (a quarter of an 8-bit step).
  Scene scene = empty_scene(17, 96, 64, 1.3, 3.0);
  SceneObject cube = turning_hypercube(17, 2, 0.7);
  cube.style.opacity = 0.002f;
  cube.style.edge_width_px = 1.0f;
  cube.style.vertex_radius_px = 0.0f;
  cube.style.depth_cue = DepthCue::kFade;
  scene.objects.push_back(std::move(cube));
  const StrokePictures p = render_fast_and_ordered(scene, 1, false, 2);
  const float worst = max_difference(p.fast, p.ordered);
  std::printf("17-cube: worst channel difference %.3g\n", worst);
  EXPECT_LE(worst, 1e-3f);
  EXPECT_GT(p.fast.at(48, 32).a, 0.5f);
}

}  // namespace
}  // namespace ndr
