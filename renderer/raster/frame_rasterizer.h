#pragma once
// FrameRasterizer: a frame's draw list (draw_list.h) into a framebuffer. It chooses once per
// frame how the tiles composite (compositor.h) and hands the tiles to the tile scheduler
// (tile_scheduler.h):
//
//   faces in the frame                                   → FragmentCompositor (the A-buffer, or
//                                                          its paths for faces of one colour)
//   strokes of one straight colour, no depth plane       → TransmittanceCompositor
//   dots only, left unsorted (DrawList::dots_unsorted)   → dot splats (dot_splats.h)
//   otherwise                                            → OrderedCompositor ("over", the
//   reference)
//
// The fast paths of one straight colour (FastPaths::kAll: faces of one colour through their
// transmittance, strokes of one colour through theirs) give the reference's picture within float
// rounding; FastPaths::kNone takes the reference paths only (for tests and benchmarks to compare).
// A FrameRasterizer is immutable and shared by every worker thread.

#include <ndrender/raster/compositor.h>
#include <ndrender/raster/dot_splats.h>
#include <ndrender/raster/draw_list.h>
#include <ndrender/raster/fragment_compositor.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/raster_kernels.h>
#include <ndrender/raster/tile_scheduler.h>
#include <ndrender/raster/transmittance_compositor.h>

#include <atomic>
#include <optional>

namespace ndr {

// A worker's rasteriser scratch, reused from frame to frame.
struct RasterWorkspace {
  BinnedFrame bins;
  CompositorBuffers buffers;
  DotBins dots;  // frames of dots only (dot_splats.h)
};

class FrameRasterizer {
 public:
  // 256 × 256 pixels: 1 MiB of float RGBA, 256 KiB of transmittance; a stroke is cut into fewer
  // tiles' pieces than at 128, each of which repeats the stroke's set-up.
  static constexpr int kTile = 256;
  // Tiles of a scene that draws faces: the A-buffer's bands span a tile, and faces of several
  // colours draw faster at 128 px.
  static constexpr int kFaceTile = 128;
  // Tiles drawn on different threads mark and restore different cells of the dirty set.
  static_assert(kTile % Framebuffer::kDirtyRows == 0 && kTile % Framebuffer::kDirtyColumns == 0);
  static_assert(kFaceTile % Framebuffer::kDirtyRows == 0 &&
                kFaceTile % Framebuffer::kDirtyColumns == 0 && kTile % kFaceTile == 0);
  static_assert(kTile <= 64 * OpaqueBlocks::kBlock);

  enum class FastPaths { kAll, kNone };
  // The straight colours the fast paths take for `scene` (none with FastPaths::kNone).
  struct OneColors {
    std::optional<LinearRgb> faces, strokes;
    bool k_buffer = false;  // faces of several colours through their k-buffer (face_k_buffer.h)
  };
  static OneColors one_colors(const Scene& scene, FastPaths fast_paths);

  // `kernels`: the instruction set of the strokes' transmittance and the faces' k-buffer
  // (raster_kernels.h: the
  // process's by default; tests compare the tables).
  FrameRasterizer(const Scene& scene, const OneColors& colors,
                  const RasterKernels& kernels = raster_kernels());
  // The compositors refer to one another: not copied.
  FrameRasterizer(const FrameRasterizer&) = delete;
  FrameRasterizer& operator=(const FrameRasterizer&) = delete;

  // `threads` > 1 draws the tiles of this one frame on that many threads; the picture is the same
  // for any count. The framebuffer has the scene's size.
  // Once *cancel is true no new tile starts (TileScheduler::run): the frame is not whole.
  void draw(const DrawList& list, RasterWorkspace& workspace, Framebuffer& framebuffer,
            int threads = 1, const std::atomic<bool>* cancel = nullptr) const;

  const std::optional<LinearRgb>& face_color() const { return colors_.faces; }
  const std::optional<LinearRgb>& stroke_color() const { return colors_.strokes; }

 private:
  const Compositor& compositor(const DrawList& list, const Framebuffer& framebuffer) const;

  OneColors colors_;
  int tile_ = kTile;  // kTile, or kFaceTile when the scene draws faces
  OrderedCompositor ordered_;
  std::optional<TransmittanceCompositor> strokes_;
  FragmentCompositor faces_strokes_over_;
  std::optional<FragmentCompositor> faces_strokes_transmittance_;
};

}  // namespace ndr
