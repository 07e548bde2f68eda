// The rasteriser against answers known in closed form: lit-pixel spans of axis-aligned strokes,
// coverage that sums to the stroke's width and area, clipping of far-away ends, compositing.
#include <gtest/gtest.h>
#include <ndrender/raster/coverage_profile.h>
#include <ndrender/raster/line_rasterizer.h>

#include <cmath>

namespace ndr {
namespace {

constexpr Rgba kWhite{1, 1, 1, 1};

StrokeEnd at(double x, double y, Rgba c = kWhite) { return {x, y, c, 0.0f}; }

Framebuffer blank(int w, int h) {
  Framebuffer fb(w, h);
  fb.clear({0, 0, 0, 0});
  return fb;
}

int lit_pixels(const Framebuffer& fb, float threshold = 0.5f) {
  int n = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) n += fb.at(x, y).a >= threshold;
  return n;
}

TEST(LineRasterizer, HorizontalEdgeCoversKnownSpan) {
  // Aliased (quality 0), width 1 (half-width ½): a pixel is lit iff its centre is within ½ px of
  // the segment (10.5, 20.5)–(29.5, 20.5). Row 20's centres x + ½ for x = 10 … 29 are on the
  // segment, x = 9 and x = 30 are 1 px from its ends, rows 19 and 21 are 1 px away: exactly 20.
  Framebuffer fb = blank(40, 40);
  draw_stroke(fb, CoverageProfile(0.5f, 0), at(10.5, 20.5), at(29.5, 20.5));
  EXPECT_EQ(lit_pixels(fb, 1.0f), 20);
  EXPECT_EQ(lit_pixels(fb, 1e-6f), 20);
  for (int x = 10; x <= 29; ++x) EXPECT_EQ(fb.at(x, 20).a, 1.0f) << x;
}

TEST(LineRasterizer, VerticalEdgeCoversKnownSpan) {
  // Width 3 (half-width 1.5), column-aligned: columns 4, 5, 6 (centres within 1.5 of x = 5.5)
  // for rows 2 … 11 (centres on the segment 2.5 … 11.5), and the round caps reach rows 1 and 12
  // only in column 5 (distance 1 ≤ 1.5; the neighbours are √2 ≈ 1.41 ≤ 1.5 away, so they are lit
  // too): 3 × 10 + 2 × 3 = 36 pixels.
  Framebuffer fb = blank(12, 16);
  draw_stroke(fb, CoverageProfile(1.5f, 0), at(5.5, 2.5), at(5.5, 11.5));
  EXPECT_EQ(lit_pixels(fb), 36);
  EXPECT_EQ(fb.at(5, 0).a, 0.0f);  // 2 px beyond the end
  EXPECT_EQ(fb.at(3, 6).a, 0.0f);  // 2 px beside the line
}

// Each filter's integer translates sum to one, so across a long horizontal line every column's
// coverage sums to the line's width, wherever the line sits between pixel centres.
// Tolerance 2e-3: the coverage table samples d within ½·R/1024 ≈ 0.001 px, times the filter's
// slope (≤ 1), over the 3–5 pixels of a column.
TEST(LineRasterizer, ColumnCoverageSumsToTheWidth) {
  for (int quality : {1, 2, 3}) {
    for (float width : {0.6f, 1.0f, 1.5f, 3.0f}) {
      for (double y : {20.0, 20.3, 20.5, 20.77}) {
        Framebuffer fb = blank(60, 40);
        draw_stroke(fb, CoverageProfile(0.5f * width, quality), at(5, y), at(55, y));
        for (int x = 15; x < 45; x += 7) {
          double sum = 0;
          for (int row = 0; row < fb.height(); ++row) sum += fb.at(x, row).a;
          // The Gaussian's translates sum to 1 ± 1.5 % (a ripple of period 1 px), and it is cut at
          // 3σ.
          const double tolerance = quality == 3 ? 1e-2 : 2e-3;
          EXPECT_NEAR(sum, width, tolerance)
              << "quality " << quality << " width " << width << " y " << y;
        }
      }
    }
  }
}

TEST(LineRasterizer, DiagonalCoverageSumsToTheCapsuleArea) {
  // Total coverage of a stroke is its area: L·w + π(w/2)² (a capsule). For a line at 30° the
  // per-pixel filter sum is no longer exactly one; 1 % covers that and the cap approximation.
  const double w = 2.0, length = 60.0, angle = 0.5236;
  Framebuffer fb = blank(100, 100);
  const double x0 = 20, y0 = 30;
  draw_stroke(fb, CoverageProfile(float(w / 2), 2), at(x0, y0),
              at(x0 + length * std::cos(angle), y0 + length * std::sin(angle)));
  double sum = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) sum += fb.at(x, y).a;
  const double area = length * w + M_PI * (w / 2) * (w / 2);
  EXPECT_NEAR(sum / area, 1.0, 0.01);
}

TEST(LineRasterizer, DotIsRoundAndCentred) {
  // A dot of radius 3 at the centre of pixel (10, 10): symmetric in x and y, brightest there.
  Framebuffer fb = blank(21, 21);
  draw_dot(fb, CoverageProfile(3.0f, 2), at(10.5, 10.5));
  EXPECT_FLOAT_EQ(fb.at(10, 10).a, 1.0f);
  for (int k = 1; k <= 4; ++k) {
    EXPECT_FLOAT_EQ(fb.at(10 + k, 10).a, fb.at(10 - k, 10).a);
    EXPECT_FLOAT_EQ(fb.at(10, 10 + k).a, fb.at(10 - k, 10).a);
  }
  EXPECT_EQ(fb.at(10 + 5, 10).a, 0.0f);  // beyond radius + filter reach (4 px)
}

TEST(LineRasterizer, FarAwayEndsAreClippedNotLost) {
  // A segment whose ends lie 10⁹ px outside (as after near-plane clipping) still draws its row.
  Framebuffer fb = blank(50, 10);
  draw_stroke(fb, CoverageProfile(0.5f, 0), at(-1e9, 5.5), at(1e9, 5.5));
  for (int x = 0; x < 50; ++x) EXPECT_EQ(fb.at(x, 5).a, 1.0f) << x;
  EXPECT_EQ(lit_pixels(fb), 50);
}

TEST(LineRasterizer, NonFiniteEndsDrawNothing) {
  Framebuffer fb = blank(10, 10);
  draw_stroke(fb, CoverageProfile(0.5f, 2), at(std::nan(""), 5), at(5, 5));
  draw_stroke(fb, CoverageProfile(0.5f, 2), at(INFINITY, 5), at(5, 5));
  EXPECT_EQ(lit_pixels(fb, 1e-9f), 0);
}

TEST(LineRasterizer, ColourIsInterpolatedAlongTheStroke) {
  Framebuffer fb = blank(40, 5);
  draw_stroke(fb, CoverageProfile(1.0f, 0), at(0.5, 2.5, {1, 0, 0, 1}),
              at(38.5, 2.5, {0, 0, 1, 1}));
  EXPECT_NEAR(fb.at(0, 2).r, 1.0f, 1e-6);
  EXPECT_NEAR(fb.at(19, 2).r, 0.5f, 1e-6);  // the middle pixel, t = 19/38
  EXPECT_NEAR(fb.at(19, 2).b, 0.5f, 1e-6);
  EXPECT_NEAR(fb.at(38, 2).b, 1.0f, 1e-6);
}

TEST(Compositing, OverIsPremultipliedPorterDuff) {
  // Half-transparent red over opaque blue-grey: C = C_s + C_d·(1 − α_s), α = α_s + α_d·(1 − α_s).
  float dst[4] = {0.2f, 0.3f, 0.8f, 1.0f};
  composite_over(dst, {0.5f, 0.0f, 0.0f, 0.5f});
  EXPECT_FLOAT_EQ(dst[0], 0.5f + 0.2f * 0.5f);
  EXPECT_FLOAT_EQ(dst[1], 0.15f);
  EXPECT_FLOAT_EQ(dst[2], 0.4f);
  EXPECT_FLOAT_EQ(dst[3], 1.0f);
  // Over a transparent pixel the source is unchanged; an opaque source replaces anything.
  float clear[4] = {0, 0, 0, 0};
  composite_over(clear, {0.1f, 0.2f, 0.3f, 0.4f});
  EXPECT_FLOAT_EQ(clear[2], 0.3f);
  EXPECT_FLOAT_EQ(clear[3], 0.4f);
  composite_over(dst, {0.9f, 0.8f, 0.7f, 1.0f});
  EXPECT_FLOAT_EQ(dst[0], 0.9f);
  EXPECT_FLOAT_EQ(dst[3], 1.0f);
}

TEST(Compositing, TwoHalfStrokesMakeThreeQuarters) {
  // Two strokes of opacity ½ over the same pixel: α = ½ + ½·½ = ¾ (not 1: "over", not "add").
  Framebuffer fb = blank(10, 10);
  const Rgba half{0.5f, 0.5f, 0.5f, 0.5f};
  draw_stroke(fb, CoverageProfile(1.0f, 0), at(0, 5.5, half), at(10, 5.5, half));
  draw_stroke(fb, CoverageProfile(1.0f, 0), at(5.5, 0, half), at(5.5, 10, half));
  EXPECT_FLOAT_EQ(fb.at(5, 5).a, 0.75f);
  EXPECT_FLOAT_EQ(fb.at(1, 5).a, 0.5f);
}

TEST(CoverageProfile, ExactValuesOfTheFilters) {
  // Box, half-width ½ at d = 0: the whole pixel. At d = ½: half of it.
  EXPECT_FLOAT_EQ(CoverageProfile(0.5f, 1).exact(0.0f), 1.0f);
  EXPECT_FLOAT_EQ(CoverageProfile(0.5f, 1).exact(0.5f), 0.5f);
  // Tent (1 − |s|) over [−½, ½] = 1 − 2·(½·½·½) = ¾; a thin line keeps its weight: ∫ = 2h·(1 − …).
  EXPECT_FLOAT_EQ(CoverageProfile(0.5f, 2).exact(0.0f), 0.75f);
  EXPECT_FLOAT_EQ(CoverageProfile(0.5f, 2).exact(1.5f), 0.0f);
  // The table agrees with the formula to the table's resolution (½·R/1024 px times slope ≤ 1).
  const CoverageProfile p(0.75f, 2);
  for (float d = 0; d < p.reach(); d += 0.01f)
    EXPECT_NEAR(p.at_squared(d * d), p.exact(d), 2e-3) << d;
  EXPECT_EQ(p.at_squared(p.reach_squared()), 0.0f);
}

}  // namespace
}  // namespace ndr
