#pragma once
// Anti-aliased strokes into a Framebuffer: the capsule of all points within the profile's reach
// of a segment a–b (round caps; a == b is a round dot).
//
// For each pixel centre q near the segment: t = clamp((q − a)·(b − a) / |b − a|², 0, 1) is the
// nearest point's parameter, d² = |q − (a + t(b − a))|² its squared distance, the coverage is
// CoverageProfile::at_squared(d²), the colour and depth are interpolated at t, and the
// premultiplied colour × coverage is composited "over" the pixel (framebuffer.h).
//
// Each row is visited only across the capsule: the intersection of the segment's extent in the
// row's slab (grown by the reach) and of the infinite band |distance to the line| ≤ reach, so a
// long diagonal costs its area, not its bounding box. Coordinates are pixels (pixel (i, j) is
// centred at (i + ½, j + ½)); they may be anywhere — even far outside the picture after
// near-plane clipping: prepare_stroke() first clips the segment, in double precision, to the
// picture grown by the reach. Non-finite ends draw nothing.
//
// Strokes can be drawn whole (draw_stroke) or tile by tile (prepare_stroke, for_each_tile,
// fill_stroke with a clip rectangle): the tile scheduler bins a frame's strokes into tiles so that
// every tile's pixels stay in cache while its strokes are drawn, in their order.

#include <ndrender/raster/coverage_profile.h>
#include <ndrender/raster/framebuffer.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace ndr {

struct StrokeEnd {
  double x = 0, y = 0;  // pixels
  Rgba color;           // premultiplied, linear
  float depth = 0;      // for the depth plane, if the framebuffer has one
};

// Pixels x0 ≤ x < x1, y0 ≤ y < y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// A stroke clipped to the picture and set up for drawing, in float.
struct PreparedStroke {
  float ax = 0, ay = 0, dx = 0, dy = 0;
  float inv_length2 = 0;      // 0 for a dot: every pixel's nearest point is a
  float band_half_width = 0;  // horizontal half-width of the band |distance to the line| ≤ reach
  Rgba c0, dc;                // colour at a, and its change to b
  float z0 = 0, dz = 0;
  float reach = 0;
  bool gradient = false;

  // The x range of pixel centres in the horizontal slab y_lo ≤ y ≤ y_hi that can be within the
  // reach; empty (lo > hi) when none.
  void slab_x_range(float y_lo, float y_hi, float& x_lo, float& x_hi) const {
    if (dy == 0.0f) {  // horizontal, or a dot: the slab meets all of it or none of it
      x_lo = std::min(ax, ax + dx) - reach;
      x_hi = std::max(ax, ax + dx) + reach;
      return;
    }
    // The segment's part inside the slab grown by the reach, itself grown by the reach …
    float ta = (y_lo - reach - ay) / dy, tb = (y_hi + reach - ay) / dy;
    if (ta > tb) std::swap(ta, tb);
    ta = std::max(ta, 0.0f);
    tb = std::min(tb, 1.0f);
    if (ta > tb) {
      x_lo = 1.0f, x_hi = 0.0f;
      return;
    }
    x_lo = std::min(ax + ta * dx, ax + tb * dx) - reach;
    x_hi = std::max(ax + ta * dx, ax + tb * dx) + reach;
    // … intersected with the band around the whole line, across the slab.
    if (inv_length2 > 0.0f) {
      const float xa = ax + (y_lo - ay) * dx / dy, xb = ax + (y_hi - ay) * dx / dy;
      x_lo = std::max(x_lo, std::min(xa, xb) - band_half_width);
      x_hi = std::min(x_hi, std::max(xa, xb) + band_half_width);
    }
  }
};

// nullopt when nothing of the stroke can reach a pixel of a width × height picture.
std::optional<PreparedStroke> prepare_stroke(int width, int height, const CoverageProfile& profile,
                                             const StrokeEnd& a, const StrokeEnd& b);

// Draws the part of the stroke inside `clip` (which must lie inside the framebuffer), after
// marking the pixels it may write dirty (framebuffer.h) — unless `clip_marked`: the caller has
// marked the whole clip already (a tile with many strokes, where marking each would cost more
// than restoring the whole tile).
void fill_stroke(Framebuffer& framebuffer, const CoverageProfile& profile,
                 const PreparedStroke& stroke, const PixelRect& clip, bool clip_marked = false);

// The transmittance of every pixel of a tile, for strokes of one straight colour
// (stroke_transmittance.h), kept as two factors so that every stroke's scanlines run along
// contiguous floats: with w × h the tile's size and (x₀, y₀) its corner,
//   T(x, y) = rows[(y − y₀)·w + x − x₀] · columns[(x − x₀)·h + y − y₀],
// shallow strokes multiplying `rows`, steep ones `columns` (the transposed layout: their
// scanlines are columns). Each holds w·h floats: a drawing thread's own, small enough to stay in
// its cache while the tile's strokes are drawn.
struct TransmittancePlanes {
  float* rows = nullptr;
  float* columns = nullptr;
  PixelRect tile;

  int width() const { return tile.x1 - tile.x0; }
  int height() const { return tile.y1 - tile.y0; }
  float& row_factor(int x, int y) const {
    return rows[std::size_t(y - tile.y0) * width() + (x - tile.x0)];
  }
  float& column_factor(int x, int y) const {
    return columns[std::size_t(x - tile.x0) * height() + (y - tile.y0)];
  }
  float at(int x, int y) const { return row_factor(x, y) * column_factor(x, y); }
};

// The 8 × 8-pixel blocks of a tile whose every pixel's transmittance is opaque to float rounding
// (OpaqueBlocks, stroke_transmittance.h), as two bit masks: rows[by] bit bx, and the same
// transposed, columns[bx] bit by, for block (bx, by) of the tile. Null: none is known.
struct OpaqueMasks {
  static constexpr int kBlock = 8;
  const std::uint64_t* rows = nullptr;
  const std::uint64_t* columns = nullptr;

  // The bits lo … hi of a mask, 0 ≤ lo ≤ hi ≤ 63 (2 << 63 wraps to 0, and 0 − 1 is all ones).
  static constexpr std::uint64_t bits(int lo, int hi) {
    return ((std::uint64_t{2} << (hi - lo)) - 1) << lo;
  }
};

// The same pixels as fill_stroke, within planes.tile, for a stroke among strokes of one straight
// colour: each pixel's transmittance (one of its two factors) is multiplied by 1 − α·coverage, α
// the stroke's alpha at the pixel's nearest point. Nothing is composited or marked dirty. A
// scanline whose pixels all lie in `opaque` blocks is skipped: more factors would only move
// their colour by float rounding.
// Through the process's kernels (raster_kernels.h), or those given.
void fill_stroke_transmittance(const TransmittancePlanes& planes, const CoverageProfile& profile,
                               const PreparedStroke& stroke, const OpaqueMasks& opaque = {});
struct RasterKernels;
void fill_stroke_transmittance(const TransmittancePlanes& planes, const CoverageProfile& profile,
                               const PreparedStroke& stroke, const OpaqueMasks& opaque,
                               const RasterKernels& kernels);

class FragmentBuffer;
// The same pixels as fill_stroke, as fragments (colour × coverage, depth) for the A-buffer
// (fragment_buffer.h) instead of composited; `clip` inside the buffer's band.
void collect_stroke(Framebuffer& framebuffer, const CoverageProfile& profile,
                    const PreparedStroke& stroke, const PixelRect& clip, FragmentBuffer& out);

// fn(tile_x, tile_y) for every tile (tile × tile pixels, tiles_x × tiles_y of them) that the
// stroke may touch, row by row.
template <class Fn>
void for_each_tile(const PreparedStroke& s, int tile, int tiles_x, int tiles_y, Fn&& fn) {
  const float y_lo = std::min(s.ay, s.ay + s.dy) - s.reach,
              y_hi = std::max(s.ay, s.ay + s.dy) + s.reach;
  const int row_lo = std::max(0, static_cast<int>(std::floor(y_lo / tile)));
  const int row_hi = std::min(tiles_y - 1, static_cast<int>(std::floor(y_hi / tile)));
  for (int ty = row_lo; ty <= row_hi; ++ty) {
    float x_lo, x_hi;
    s.slab_x_range(float(ty * tile), float((ty + 1) * tile), x_lo, x_hi);
    if (x_lo > x_hi) continue;
    const int col_lo = std::max(0, static_cast<int>(std::floor(x_lo / tile)));
    const int col_hi = std::min(tiles_x - 1, static_cast<int>(std::floor(x_hi / tile)));
    for (int tx = col_lo; tx <= col_hi; ++tx) fn(tx, ty);
  }
}

// The whole stroke at once.
void draw_stroke(Framebuffer& framebuffer, const CoverageProfile& profile, const StrokeEnd& a,
                 const StrokeEnd& b);

inline void draw_dot(Framebuffer& framebuffer, const CoverageProfile& profile,
                     const StrokeEnd& centre) {
  draw_stroke(framebuffer, profile, centre, centre);
}

}  // namespace ndr
