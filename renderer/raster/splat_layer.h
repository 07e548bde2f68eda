#pragma once
// SplatLayer: a dense tile's dots composited near to far, skipping the ones already hidden.
//
// A tile's splats, sorted far to near (dot_splats.h), are drawn in the reverse order, nearest
// first, into a layer of their own (premultiplied RGBA, transparent at the start) with the
// "under" operator, per pixel:
//
//   L ← L + src·(1 − α_L),   src = colour·coverage,
//
// so that T = 1 − α_L is the light that still passes through the splats drawn so far. The layer
// then goes "over" what lies beneath it (the background and the trail dots, F): F ← L + F·(1 −
// α_L). "over" is associative, so in exact arithmetic this is every splat composited "over" F far
// to near, the reference's order (ties: the reverse of the far-to-near order, so equal depths keep
// the draw list's scene order); in float the two differ by rounding only.
//
// Occlusion. The layer keeps, per block of kBlock × kBlock pixels, the smallest α of its pixels
// (rescanned only when asked after a splat touched the block). A splat is skipped when every
// block its rectangle meets has α ≥ 1 − ε. Bound: let s be the moment a pixel's T fell below ε.
// Whatever is composited at that pixel afterwards (farther splats, then F) enters its final value
// as L_s + T_s·R, with R the composite of the rest; every colour's straight components lie in
// [0, 1] (the scene's linear-light colours, depth cues and fades do not exceed them), so R does
// too, and skipping any of the rest changes only R. Each channel of the final pixel therefore moves
// by less than ε (plus float rounding) against drawing every splat. ε = 0 skips only splats under
// pixels of α exactly 1, which changes nothing: T·src = 0 there.
//
// A tile of few coats of dots (dot_splats.h chooses) is drawn far to near "over" the framebuffer
// instead, with the reference's own operations: its picture bit for bit.
//
// The kernels (portable, AVX2: the same operations in the same order, no FMA, so both levels
// give the same bits) compute each row's coverages as the reference does (the disc's chord a
// row, CoverageProfile::at_squared of each pixel centre's squared distance), all rows of a dot
// first so that their square roots and table reads overlap.

#include <ndrender/core/scratch_array.h>
#include <ndrender/raster/coverage_profile.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>

#include <array>
#include <cstddef>
#include <cstdint>

namespace ndr {

// The dot frames' tiles: as the strokes' (FrameRasterizer::kTile), 1 MiB of float RGBA.
inline constexpr int kDotTile = 256;

// The largest reach the batched kernel draws; wider dots are drawn row by row.
inline constexpr float kFastReach = 15.5f;

// The default ε: 1/4096 of full scale per channel in linear light (in 8-bit sRGB at most 0.8 of
// a level, at black where the curve is steepest).
inline constexpr float kSkipTransmittance = 1.0f / 4096;

// One dot as binned: its centre and colour as prepare_stroke gives them (its depth is in the
// sort's key, dot_splats.h).
struct Splat {
  float x = 0, y = 0;
  Rgba color;
  const CoverageProfile* profile = nullptr;
};

// A drawing worker's layer, reused from tile to tile.
struct SplatLayer {
  static constexpr int kBlock = 8;
  static constexpr int kBlocks = kDotTile / kBlock;                  // per side
  static constexpr std::size_t kStride = std::size_t{kDotTile} * 4;  // floats a row
  static_assert(kDotTile % kBlock == 0 && kBlock == 8);              // kernels shift by 3

  ScratchArray<float> pixels;  // kDotTile rows of kStride floats; a block is written once touched
  // Per block: a lower bound of its pixels' α (−1: not touched yet, its pixels not written), and
  // whether a splat touched it since it was last scanned.
  std::array<float, std::size_t{kBlocks} * kBlocks> min_alpha{};
  std::array<bool, std::size_t{kBlocks} * kBlocks> stale{};
};

// Draws splats[count − 1], …, splats[0] (far to near) of the tile `rect` into `layer`, nearest
// first, skipping hidden ones (ε = skip_transmittance); the layer starts transparent. Returns
// the number of splats drawn.
using DrawSplatsUnder = std::size_t (*)(SplatLayer& layer, const Splat* splats, std::size_t count,
                                        const PixelRect& rect, float skip_transmittance);
// The kernel of this process's SIMD level (core/simd.h).
DrawSplatsUnder draw_splats_under_kernel();
// The portable kernel, whatever the level.
DrawSplatsUnder draw_splats_under_portable();

// Draws splats[0], …, splats[count − 1] (far to near) of the tile `rect` "over" the framebuffer
// (marked dirty), with the reference's float operations: its picture bit for bit.
using DrawSplatsOver = void (*)(Framebuffer& framebuffer, const Splat* splats, std::size_t count,
                                const PixelRect& rect);
DrawSplatsOver draw_splats_over_kernel();

// The layer "over" the framebuffer's pixels of `rect` (only the blocks a splat touched).
void composite_layer(const SplatLayer& layer, Framebuffer& framebuffer, const PixelRect& rect);

}  // namespace ndr
