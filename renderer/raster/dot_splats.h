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
// them (a tile's dots, sorted, are the frame's order restricted to the tile).
//
// A tile of many splats (more than mark_tile_strokes) without a depth plane gathers them in that
// order; if they cover it more than three times over, it draws them nearest first into a layer
// of their own with the "under" operator, skipping dots under pixels already opaque to within ε,
// then puts the layer over the tile (splat_layer.h): each channel within ε plus rounding of the
// reference's picture (OrderedCompositor over the sorted draw list, compositor.h). Otherwise it
// draws them far to near "over" the tile with the reference's own operations, as a tile of few
// splats or a framebuffer with a depth plane does through fill_stroke itself: there the picture
// is the reference's bit for bit.
//
// Sort key: the depth as a float, +0 for −0, its bits mapped so that the unsigned order of keys
// is the descending order of depths (far first); sorted by 8-bit digits, least significant first,
// skipping a digit that every splat of the tile shares.

#include <ndrender/core/scratch_array.h>
#include <ndrender/raster/draw_list.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/splat_layer.h>
#include <ndrender/raster/tile_scheduler.h>

#include <atomic>
#include <cstdint>
#include <vector>

namespace ndr {

// Far to near: a < b when a's depth is the larger (−0 as +0, so equal depths tie).
std::uint32_t depth_key(float depth);
// The depth a key was made from (+0 for −0).
float key_depth(std::uint32_t key);

// The most binning workers: each adds a step to finding a tile's splat by its index.
inline constexpr int kMaxBinners = 4;

// A worker's scratch for frames of dots, reused from frame to frame.
struct DotBins {
  TileGrid grid;
  // Every dot of the frame by its index in scene order (objects one after the other); only the
  // binned ones are written.
  ScratchArray<Splat> splats;
  // Per binning worker, per tile: (key << 32 | index in `splats`) of the splats that may touch
  // it, in scene order (worker w's after worker w − 1's).
  std::vector<std::vector<std::vector<std::uint64_t>>> entries;
  std::vector<std::vector<std::uint32_t>> trail_dots;  // per tile: indices into trail_dots
  std::vector<std::uint32_t> tile_order;               // most splats first
  // Per drawing worker: the sort's two buffers of (key << 32 | index in the tile).
  std::vector<ScratchArray<std::uint64_t>> order, order_scratch;
  std::vector<ScratchArray<Splat>> sorted;  // per drawing worker: its tile's splats in order
  std::vector<SplatLayer> layers;           // per drawing worker
};

// Sorts `entries` (key in the high 32 bits) by key, stably; `scratch` has the same length.
// The result is in `entries`.
void radix_sort_keys(std::uint64_t* entries, std::uint64_t* scratch, std::size_t count);

// Draws a list with dots_unsorted into `framebuffer` (its background set), on `threads` threads
// (the same picture for any count). Once *cancel is true no new tile starts. Dense tiles skip
// dots hidden to within skip_transmittance (ε, splat_layer.h).
void draw_dot_frame(const DrawList& list, DotBins& bins, Framebuffer& framebuffer, int threads,
                    const std::atomic<bool>* cancel = nullptr,
                    float skip_transmittance = kSkipTransmittance);

static_assert(kDotTile % Framebuffer::kDirtyRows == 0 &&
              kDotTile % Framebuffer::kDirtyColumns == 0);

}  // namespace ndr
