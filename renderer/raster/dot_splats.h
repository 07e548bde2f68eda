#pragma once
// Dot splats: a frame whose draw list is dots only (a point cloud: no edges, faces or curves),
// drawn without the generic strokes' machinery. The draw list leaves such a frame in scene order
// (DrawList::dots_unsorted, draw_list.h); here every dot becomes a splat (its centre, its
// premultiplied colour, its profile and its depth as a sort key), binned into the tiles it may
// touch, in scene order; then each tile, on its own thread,
//
//   sorts its splats far to near by depth with a stable radix sort (ties keep scene order),
//   draws its trail dots, then its splats in that order.
//
// Each pixel sees the dots that touch it in the same order as the whole frame's sort would give
// them (a tile's dots, sorted, are the frame's order restricted to the tile), so the picture is
// the reference's (OrderedCompositor over the sorted draw list, compositor.h).
//
// A splat is drawn with the reference's own formulas: the scanlines of its reach's disc (one
// chord a row), each pixel's coverage from its squared distance to the centre
// (CoverageProfile::at_squared), composited "over" — faster: all rows' coverages first, eight at a
// time with AVX2 (the table by scalar loads), then the pixels, two a register; the same float
// operations in the same order (no FMA), so every level gives the reference's bits.
// A tile with few dots, a framebuffer with a depth plane or a dot wider than kFastReach draws
// through fill_stroke itself, in the same sorted order.
//
// Sort key: the depth as a float, +0 for −0, its bits mapped so that the unsigned order of keys
// is the descending order of depths (far first); sorted by 8-bit digits, least significant first,
// skipping a digit that every splat of the tile shares.

#include <ndrender/core/scratch_array.h>
#include <ndrender/raster/draw_list.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/tile_scheduler.h>

#include <atomic>
#include <cstdint>
#include <vector>

namespace ndr {

// One dot as binned: its centre and colour as prepare_stroke gives them, and its depth key.
struct Splat {
  float x = 0, y = 0;
  Rgba color;
  std::uint32_t key = 0;  // depth_key(depth)
  float depth = 0;        // for a depth plane
  const CoverageProfile* profile = nullptr;
};

// Far to near: a < b when a's depth is the larger (−0 as +0, so equal depths tie).
std::uint32_t depth_key(float depth);
// The depth a key was made from (+0 for −0).
float key_depth(std::uint32_t key);

// A worker's scratch for frames of dots, reused from frame to frame.
struct DotBins {
  TileGrid grid;
  // Per binning worker, per tile: its splats in scene order (worker w's after worker w − 1's).
  std::vector<std::vector<std::vector<Splat>>> splats;
  std::vector<std::vector<std::uint32_t>> trail_dots;  // per tile: indices into trail_dots
  std::vector<std::uint32_t> tile_order;               // most splats first
  // Per drawing worker: the sort's two buffers of (key << 32 | index in the tile).
  std::vector<ScratchArray<std::uint64_t>> order, order_scratch;
};

// Sorts `entries` (key in the high 32 bits) by key, stably; `scratch` has the same length.
// The result is in `entries`.
void radix_sort_keys(std::uint64_t* entries, std::uint64_t* scratch, std::size_t count);

// Draws a list with dots_unsorted into `framebuffer` (its background set), on `threads` threads
// (the same picture for any count). Once *cancel is true no new tile starts.
void draw_dot_frame(const DrawList& list, DotBins& bins, Framebuffer& framebuffer, int threads,
                    const std::atomic<bool>* cancel = nullptr);

// The tiles' size: as the strokes' (FrameRasterizer::kTile), 1 MiB of float RGBA.
inline constexpr int kDotTile = 256;
static_assert(kDotTile % Framebuffer::kDirtyRows == 0 &&
              kDotTile % Framebuffer::kDirtyColumns == 0);

// The largest reach the fast kernels draw (wider dots go through fill_stroke).
inline constexpr float kFastReach = 15.5f;

}  // namespace ndr
