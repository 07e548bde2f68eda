#pragma once
// Strokes of one straight colour: the transmittance path of the rasteriser.
//
// "over" of premultiplied colours does not commute in general, which is why the rasteriser draws
// strokes far to near. It does when every stroke has the same straight (not premultiplied)
// colour c: with c̄ = (c_r, c_g, c_b, 1) and a stroke's alpha αᵢ at a pixel (its opacity, depth
// fade and coverage), "over" is C ← c̄·αᵢ + (1 − αᵢ)·C, that is C − c̄ ← (1 − αᵢ)·(C − c̄), so
// after strokes 1..n in any order
//   C_n = c̄·(1 − T) + C_0·T,   T = Πᵢ (1 − αᵢ)
// — the same algebra as the faces' fast path (face_transmittance.h, renderer/math/README.md §8),
// and the same float bound against drawing in order: (7n + 4)·2⁻²⁴ per channel for n strokes at a
// pixel. So such a frame needs no depth sort, and a tile with many strokes keeps its pixels'
// transmittance instead of their four channels, and composites once
// (resolve_stroke_transmittance). Being a product, T is kept as two factors (TransmittancePlanes in
// line_rasterizer.h): shallow strokes multiply one laid out by rows, steep ones one laid out by
// columns, so that every stroke's scanlines run along contiguous floats (fill_stroke_transmittance,
// eight pixels at a time with AVX2); T(x, y) is their product.
//
// When: FrameRasterizer asks one_stroke_color(scene) once. Edges and vertex dots of every object
// must share one straight colour at every depth: no per-edge or per-vertex colours that differ, no
// vertex dots in another colour, no kHue depth cue that changes it (kFade only changes α). Trails
// are drawn before every stroke (under them), in any colour; faces composite through the A-buffer
// (fragment_compositor.h), so a frame with faces keeps the depth sort.

#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/scene/scene.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace ndr {

// The 8 × 8-pixel blocks of a tile where every pixel's transmittance is below kOpaque = 2⁻²⁴:
// there the strokes still to come may be skipped. A pixel with T < 2⁻²⁴ is C = c̄·(1 − T) + C₀·T;
// later strokes only make T smaller, which moves C by less than T·|C₀ − c̄| < 2⁻²⁴ — float
// rounding. The middle of a dense wireframe (a 20-cube's thousands of strokes a pixel) reaches it
// long before its last stroke. scan() finds the blocks (the caller rescans every so many
// strokes; a block found opaque stays so, and is not looked at again); covers() says whether a
// stroke's reach lies inside them, and masks() hands them to fill_stroke_transmittance, which
// skips the scanlines that lie inside them.
class OpaqueBlocks {
 public:
  static constexpr int kBlock = OpaqueMasks::kBlock;
  static constexpr float kOpaque = 0x1p-24f;

  explicit OpaqueBlocks(const PixelRect& tile);  // at most 64 blocks wide
  void scan(const TransmittancePlanes& planes);
  bool covers(const PreparedStroke& stroke) const;

  const PixelRect& tile() const { return tile_; }
  // Per block row of the tile, bit bx: block bx is opaque. A copy stays true for as long as the
  // tile's transmittance is not composited: T only decreases.
  const std::vector<std::uint64_t>& rows() const { return rows_; }
  // The blocks for fill_stroke_transmittance, whose scanlines skip them.
  OpaqueMasks masks() const { return {rows_.data(), columns_.data()}; }

 private:
  PixelRect tile_;
  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<std::uint64_t> rows_;     // per block row, bit bx: block bx is opaque
  std::vector<std::uint64_t> columns_;  // the same transposed: per block column, bit by
  bool any_ = false;                    // some block is
};

// The opaque blocks of a whole picture, gathered from its tiles' OpaqueBlocks:
// TransmittanceCompositor collects them after each pass of a frame drawn in several, and skips
// binning a later stroke that would only touch pixels opaque here.
class OpaqueBlockMap {
 public:
  static constexpr int kBlock = OpaqueBlocks::kBlock;

  void reset(int width, int height);   // a width × height picture, no block opaque
  void add(const OpaqueBlocks& tile);  // a tile's opaque blocks (its corner on the block grid)
  // Whether every pixel of the picture whose centre lies within `reach` of the box
  // [x0, x1] × [y0, y1] is in an opaque block; false when none of them is in the picture.
  bool covers(double x0, double y0, double x1, double y1, double reach) const;

 private:
  int blocks_x_ = 0, blocks_y_ = 0, words_ = 0;  // words_: 64-bit words per row of blocks
  std::vector<std::uint64_t> bits_;              // row by, bit bx of the row's words: opaque
  bool any_ = false;
};

// The one straight colour of every edge and vertex dot the scene draws, or nullopt.
std::optional<LinearRgb> one_stroke_color(const Scene& scene);

// Composites every pixel of planes.tile with its transmittance T: C = c̄·(1 − T) + C·T,
// c̄ = (color, 1); and sets both factors back to 1. The caller has marked the tile dirty
// (framebuffer.h). `onto_background`: C is taken as the framebuffer's background instead of read
// (the caller has not restored the tile: every pixel of it is written here).
void resolve_stroke_transmittance(const TransmittancePlanes& planes, Framebuffer& framebuffer,
                                  const LinearRgb& color, bool onto_background);

}  // namespace ndr
