#pragma once
// TransmittanceCompositor: strokes of one straight colour (stroke_transmittance.h). "Over" then
// commutes, so a tile of many strokes keeps one transmittance per pixel, which every stroke
// multiplies by 1 − α·coverage, and composites once: the picture of the ordered path within float
// rounding ((7n + 4)·2⁻²⁴ per channel for n strokes at a pixel). Onto the background, when nothing
// is drawn in the tile before its strokes (then the tile is not restored first: every pixel is
// written). Not with a depth plane (EXR), whose tiles draw "over".
//
// In a frame of several passes (a 20-cube's ten million edges) each tile carries its
// transmittance and its opaque blocks (T < 2⁻²⁴, OpaqueBlocks) from pass to pass and composites
// once, in its last pass: a pixel opaque after a few passes skips the strokes of all the others,
// scanline by scanline; after each pass the opaque blocks go to the tile scheduler, which skips
// binning a stroke that would only touch opaque pixels. Neither skip changes the picture beyond
// that rounding, and both depend only on the draw list and the passes, never on the threads.

#include <ndrender/raster/compositor.h>
#include <ndrender/raster/raster_kernels.h>

namespace ndr {

// Strokes of one straight colour `color`: the transmittance path for tiles of many strokes
// (above kMarkTileStrokes), "over" for the others.
class TransmittanceCompositor final : public Compositor {
 public:
  // A tile on this path looks for pixels opaque to float rounding (OpaqueBlocks) every this many
  // strokes: a scan costs about as much as a few strokes (it skips the blocks already opaque).
  static constexpr std::size_t kOpaqueRescan = 1024;

  // `kernels`: the instruction set the strokes are drawn with (raster_kernels.h).
  TransmittanceCompositor(const LinearRgb& color, const RasterKernels& kernels)
      : color_(color), kernels_(kernels) {}
  void begin_frame(const TileGrid& grid, std::size_t passes, int workers,
                   CompositorBuffers& buffers) const override;
  void draw_tile(const TileInput& in, Framebuffer& framebuffer,
                 CompositorBuffers& buffers) const override;
  void end_pass(const CompositorBuffers& buffers, BinnedFrame& bins) const override;

 private:
  LinearRgb color_;
  const RasterKernels& kernels_;
  OrderedCompositor ordered_;
};

}  // namespace ndr
