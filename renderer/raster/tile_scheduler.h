#pragma once
// TileScheduler: which tile draws what, in which pass, on which thread.
//
// The rasteriser works tile by tile (TileGrid: square tiles of `size` pixels): every stroke of the
// draw list is first binned into the tiles it may touch, in drawing order; then each tile draws
// its strokes while its pixels stay in cache (a Compositor does the drawing, compositor.h). The
// picture is the same as drawing every stroke over the whole frame in order (each pixel sees the
// same strokes in the same order); only the memory traffic differs. Trail dots and faces are
// binned once per frame and drawn by the first pass.
//
// A frame of more than kPassStrokes strokes (a 15-cube and up, without faces) is binned and drawn
// in passes of that many, in drawing order, each over every tile: each pixel still sees its
// strokes in order, and memory stays bounded. The first pass is binned on every thread, each one
// binning one contiguous part of it, so the order is kept; each later pass is binned in parts,
// tasks beside the tiles of the pass before: while one thread draws a pass's heaviest tile, the
// others bin the next. A frame with faces has one pass (a tile's faces and strokes composite
// together, compositor.h).
//
// In each pass the tiles with the most work go first (a longest-first schedule, ties in index
// order), so the threads finish together; tiles share no pixel, so neither the order nor the
// thread count changes the picture. Binning may skip a stroke whose every pixel was opaque when
// the pass before the one being drawn ended (BinnedFrame::opaque_before, which the compositor
// fills, stroke_transmittance.h); that depends only on the draw list and the passes, never on the
// threads.

#include <ndrender/core/error.h>
#include <ndrender/core/scratch_array.h>
#include <ndrender/raster/draw_list.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/raster/stroke_transmittance.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ndr {

class Compositor;
struct CompositorBuffers;

// The frame cut into tiles of size × size pixels, row by row (the last row and column partial).
struct TileGrid {
  int size = 0, width = 0, height = 0, tiles_x = 0, tiles_y = 0;

  TileGrid() = default;
  TileGrid(int tile_size, int frame_width, int frame_height)
      : size(tile_size),
        width(frame_width),
        height(frame_height),
        tiles_x((frame_width + tile_size - 1) / tile_size),
        tiles_y((frame_height + tile_size - 1) / tile_size) {}
  std::size_t count() const { return std::size_t(tiles_x) * tiles_y; }
  PixelRect rect(std::size_t tile) const {
    const int tx = static_cast<int>(tile % tiles_x), ty = static_cast<int>(tile / tiles_x);
    return {tx * size, ty * size, std::min(width, (tx + 1) * size),
            std::min(height, (ty + 1) * size)};
  }
};

// A stroke as binning prepared it; a null profile: the stroke draws nothing.
struct BinnedStroke {
  PreparedStroke stroke;
  const CoverageProfile* profile = nullptr;
};

// The strokes of one part of a pass binned into tiles, tile after tile, each tile's in drawing
// order: tile t's are entries tile_start[t] … tile_start[t + 1] − 1 of binned_positions (their
// positions in the draw list). When `strokes_kept`, the strokes as prepared are pass_strokes (the
// part's, in drawing order from pass_first): a tile reads its strokes there through their
// positions, each prepared once and stored once however many tiles it touches. Only a pass of a
// frame with faces past kPassStrokes strokes does not keep them: its tiles prepare their strokes
// again, which costs time but no memory per edge.
struct BinnedPass {
  std::vector<std::size_t> tile_start;
  // Not zeroed when they grow (scratch_array.h): the binning threads write every entry first.
  ScratchArray<std::uint32_t> binned_positions;
  ScratchArray<BinnedStroke> pass_strokes;
  std::size_t pass_first = 0;
  bool strokes_kept = true;
  // Binning's scratch: per binning worker and tile, the count and then the next entry.
  std::vector<std::vector<std::size_t>> tile_next;
  // Per binning worker: the strokes not binned because every pixel they touch was opaque.
  std::vector<std::size_t> hidden;
};

// One frame's bins; reused from frame to frame.
struct BinnedFrame {
  TileGrid grid;
  std::vector<std::vector<std::uint32_t>> tile_dots;   // per tile: indices into trail_dots
  std::vector<std::vector<std::uint32_t>> tile_faces;  // per tile: indices into faces
  std::vector<std::uint32_t> faces_by_depth;           // far to near by mean depth
  // Two passes, each binned in parts (contiguous runs of the pass, in order: a tile's strokes
  // are part 0's, then part 1's, …): the tiles draw binned[drawing] while the next pass's parts
  // are binned into the other.
  std::vector<BinnedPass> binned[2];
  int drawing = 0;
  const std::vector<BinnedPass>& drawn() const { return binned[drawing]; }
  // The order the tiles of a pass are handed to the threads: most work first.
  std::vector<std::uint32_t> tile_order;
  // The opaque pixels, by blocks, as the pass before the one being drawn left them: binning
  // skips a stroke that would only touch pixels opaque there (the compositor adds to it).
  OpaqueBlockMap opaque_before;
  std::size_t strokes_hidden = 0;  // the frame's strokes so skipped (for tests and benchmarks)
  // Per thread: for the projection of edges that cross an eye's near plane.
  std::vector<std::vector<double>> scratch;

  // The strokes binned into `tile` in the pass being drawn.
  std::size_t stroke_count(std::size_t tile) const {
    std::size_t count = 0;
    for (const BinnedPass& part : drawn())
      count += part.tile_start[tile + 1] - part.tile_start[tile];
    return count;
  }
};

// The strokes of one tile in the pass being drawn, in drawing order.
class TileStrokes {
 public:
  TileStrokes(const DrawList& list, const BinnedFrame& bins, std::size_t tile)
      : list_(list), bins_(bins), tile_(tile) {}
  std::size_t count() const { return bins_.stroke_count(tile_); }
  // fn(position, stroke, profile) for each, prepared again here if the pass did not keep them.
  // `scratch`: for the projection of edges that cross an eye's near plane.
  template <class Fn>
  void for_each(std::vector<double>& scratch, Fn&& fn) const {
    for (const BinnedPass& part : bins_.drawn()) for_each_in(part, scratch, fn);
  }

 private:
  template <class Fn>
  void for_each_in(const BinnedPass& part, std::vector<double>& scratch, Fn& fn) const;

  const DrawList& list_;
  const BinnedFrame& bins_;
  std::size_t tile_;
};

// What a compositor is handed for one tile in one pass.
struct TileJob {
  std::size_t tile = 0;
  PixelRect rect;
  bool first_pass = true;       // also restores the tile and draws its trail dots and faces
  bool last_pass = true;        // composites what a transmittance carried from pass to pass
  bool several_passes = false;  // the frame is drawn in more than one pass
  int worker = 0;               // the drawing thread: its buffers (CompositorBuffers)
};

class TileScheduler {
 public:
  // The most strokes binned and kept prepared at once (BinnedPass::pass_strokes): 2^17 strokes
  // of 80 bytes (with their profiles), 10 MiB, and 4 bytes more for every tile a stroke touches
  // (binned_positions). A frame with more strokes and no faces is drawn in passes of this many,
  // in drawing order (each pass over every tile), so that no stroke is prepared twice. The draw
  // list deals a long list in scene order out to parts of this length (draw_list.h).
  static constexpr std::size_t kPassStrokes = DrawItems::kDealLimit;
  // Below this many strokes a pass is binned on one thread: starting a second costs more.
  static constexpr std::size_t kParallelBinning = std::size_t{1} << 14;

  // Draws `list` into `framebuffer` with `compositor`, tile by tile in passes, on `threads`
  // threads (the picture is the same for any count).
  // Once *cancel is true (cancel may be null) no new tile starts and it returns: the framebuffer
  // then holds part of the frame, not a picture.
  static void run(const DrawList& list, const Compositor& compositor, int tile_size,
                  BinnedFrame& bins, CompositorBuffers& buffers, Framebuffer& framebuffer,
                  int threads, const std::atomic<bool>* cancel = nullptr);

 private:
  static void bin_dots_and_faces(const DrawList& list, BinnedFrame& bins);
  // Bins the strokes at positions [first, last) of the draw list into `out` (tile_start and
  // binned_positions; if `keep`, pass_strokes too), on up to `threads` threads, the binning
  // worker w using *scratch[w] for the projection (scratch.size() ≥ threads).
  static void bin_strokes(std::size_t first, std::size_t last, bool keep, const DrawList& list,
                          const BinnedFrame& bins, BinnedPass& out,
                          std::span<std::vector<double>* const> scratch, int threads);
  // The tiles of the pass about to be drawn, most work first (ties in index order).
  static void order_tiles(BinnedFrame& bins, bool first_pass);
};

template <class Fn>
void TileStrokes::for_each_in(const BinnedPass& part, std::vector<double>& scratch, Fn& fn) const {
  const std::size_t begin = part.tile_start[tile_], end = part.tile_start[tile_ + 1];
  if (part.strokes_kept) {
    // The tile's strokes are scattered through pass_strokes (in increasing order): each is
    // fetched a few strokes ahead, while the ones before it are drawn.
    constexpr std::size_t kAhead = 4;
    const BinnedStroke* strokes = part.pass_strokes.data();
    const std::size_t first = part.pass_first;
    for (std::size_t k = begin; k < end; ++k) {
      if (k + kAhead < end)
        __builtin_prefetch(strokes + (part.binned_positions[k + kAhead] - first));
      const std::uint32_t pos = part.binned_positions[k];
      const BinnedStroke& b = strokes[pos - first];
      fn(pos, b.stroke, *b.profile);
    }
    return;
  }
  const ImageSettings& image = list_.items->scene().image;
  const int width = image.width, height = image.height;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t pos = part.binned_positions[k];
    const CoverageProfile* profile = nullptr;
    const auto ends = list_.stroke(pos, scratch, profile);
    NDR_DCHECK(ends);  // binned strokes are visible
    if (!ends) continue;
    if (const auto s = prepare_stroke(width, height, *profile, ends->first, ends->second))
      fn(pos, *s, *profile);
  }
}

}  // namespace ndr
