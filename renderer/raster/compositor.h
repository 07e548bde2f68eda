#pragma once
// Compositor: how one tile's strokes, trail dots and faces become pixels. The rasteriser
// (frame_rasterizer.h) chooses one per frame and the tile scheduler (tile_scheduler.h) hands it
// the tiles:
//
//   OrderedCompositor        "over" in drawing order, stroke after stroke: the reference;
//   TransmittanceCompositor  strokes of one straight colour: each multiplies its pixels'
//                            transmittance, and the tile composites once (stroke_transmittance.h),
//                            carried from pass to pass in a frame of several;
//   FragmentCompositor       tiles with faces: every face and stroke becomes fragments, composited
//                            per pixel in depth order (the A-buffer, fragment_buffer.h), or
//                            per pixel's k-buffer where the faces arrive nearly in order
//                            (face_k_buffer.h), or with
//                            faces of one straight colour their transmittance where no stroke is
//                            (face_transmittance.h); tiles without faces go to a strokes'
//                            compositor.
//
// Every fast path gives the reference's picture within float rounding, and is tested against it.
// A tile is "restored" before its first pass: the pixels the framebuffer's previous frame drew
// there are set back to the background (its dirty set, framebuffer.h), so the picture is the same
// whatever the framebuffer held before.

#include <ndrender/raster/face_k_buffer.h>
#include <ndrender/raster/face_transmittance.h>
#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/stroke_transmittance.h>
#include <ndrender/raster/tile_scheduler.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace ndr {

// The compositors' buffers for one frame, reused from frame to frame: per drawing thread, and
// (a transmittance carried from pass to pass) per tile.
struct CompositorBuffers {
  std::vector<FragmentBuffer> fragments;         // the A-buffer, per drawing thread
  std::vector<FaceKBuffer> k_buffers;            // faces of any colours, per drawing thread
  std::vector<FaceTransmittance> transmittance;  // faces of one colour, per drawing thread
  // Strokes of one straight colour: per drawing thread, the two factors of a tile's transmittance
  // (TransmittancePlanes, tile² floats each), all 1 between tiles.
  std::vector<std::vector<float>> stroke_transmittance;
  // The same in a frame of several passes, per tile instead: a tile's transmittance and opaque
  // blocks are carried from pass to pass and composited once, by its last pass, so that a pixel
  // opaque after one pass skips the strokes of every later one. Only tiles on this path get
  // planes: two floats a pixel of the tiles they cover.
  struct CarriedTransmittance {
    std::vector<float> planes;  // 2·tile² floats once used, all 1 between frames
    std::optional<OpaqueBlocks> opaque;
    bool pending = false;          // a pass has multiplied `planes` since they were composited
    bool onto_background = false;  // the tile was not restored: the composite writes every pixel
  };
  std::vector<CarriedTransmittance> carried_transmittance;
};

// What every compositor reads for a tile.
struct TileInput {
  const DrawList& list;
  const BinnedFrame& bins;
  const TileJob& job;
  std::vector<double>& scratch;  // the drawing thread's, for edges crossing an eye's near plane
  TileStrokes strokes() const { return TileStrokes(list, bins, job.tile); }
};

class Compositor {
 public:
  virtual ~Compositor() = default;
  // Before the first pass of a frame of `passes` passes drawn on up to `workers` threads.
  virtual void begin_frame(const TileGrid& grid, std::size_t passes, int workers,
                           CompositorBuffers& buffers) const = 0;
  // One tile in one pass; tiles share no pixel, so tiles may be drawn on several threads at once.
  virtual void draw_tile(const TileInput& in, Framebuffer& framebuffer,
                         CompositorBuffers& buffers) const = 0;
  // After each pass but the last, before the pass after next is binned: what binning may skip.
  virtual void end_pass(const CompositorBuffers& buffers, BinnedFrame& bins) const = 0;
};

// A tile with more strokes (and trail dots) than this, per 256 × 256 pixels, is marked dirty whole
// rather than stroke by stroke: so many strokes cover most of it anyway, and marking each one's
// rows would cost more than restoring the few pixels they leave clean.
inline constexpr std::size_t kMarkTileStrokes = 96;
inline std::size_t mark_tile_strokes(const TileGrid& grid) {
  return kMarkTileStrokes * std::size_t(grid.size) * grid.size / (256 * 256);
}

// "Over" in drawing order: the reference every other compositor is tested against.
class OrderedCompositor final : public Compositor {
 public:
  void begin_frame(const TileGrid&, std::size_t, int, CompositorBuffers&) const override {}
  void draw_tile(const TileInput& in, Framebuffer& framebuffer,
                 CompositorBuffers& buffers) const override;
  void end_pass(const CompositorBuffers&, BinnedFrame&) const override {}
};

// The start every compositor shares. On the first pass: restore the tile, unless `restore` is
// false (the caller writes every pixel of it). Then, if `mark_whole`, mark it dirty whole; and on
// the first pass draw its trail dots. `marked`: the tile's strokes are so many that it is marked
// whole, so they need not mark their rows.
void begin_tile(const TileInput& in, Framebuffer& framebuffer, bool restore, bool mark_whole,
                bool marked);

}  // namespace ndr
