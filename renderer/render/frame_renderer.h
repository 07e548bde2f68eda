#pragma once
// FrameRenderer: one frame of the animation, from the built scene to a finished framebuffer.
//
//   draw list   poses at t → view → projection chain → framing, in drawing order  (draw_list.h)
//   → raster    tile by tile, through the frame's compositor              (frame_rasterizer.h)
//   → overlay   the title, counter, axis glyph, legend and labels     (overlay/overlay_raster.h)
//
// Construction prepares what is fixed for the whole animation (DrawItems: the projection chain,
// eqs. 14-15, the framing, the trail paths and the stroke profiles; FrameRasterizer: the
// compositors). A FrameRenderer is immutable after construction and shared by all worker threads;
// each worker owns its FrameWorkspace and Framebuffer.

#include <ndrender/raster/draw_list.h>
#include <ndrender/raster/frame_rasterizer.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/scene/scene.h>

#include <atomic>

namespace ndr {

// A worker's per-frame scratch, reused from frame to frame.
struct FrameWorkspace {
  DrawList list;
  RasterWorkspace raster;
};

class FrameRenderer {
 public:
  using FastPaths = FrameRasterizer::FastPaths;
  using DrawOrder = DrawItems::DrawOrder;

  // `kernels`: the rasteriser's instruction set (raster_kernels.h; null: the process's).
  explicit FrameRenderer(const Scene& scene, const FramingOptions& framing_options = {},
                         FastPaths fast_paths = FastPaths::kAll,
                         const RasterKernels* kernels = nullptr);

  const Scene& scene() const { return items_.scene(); }
  const DrawItems& items() const { return items_; }
  const ProjectionChain& chain() const { return items_.chain(); }
  const Framing& framing() const { return items_.framing(); }
  Rgba background() const { return items_.background(); }
  // The straight colour of every face (of every edge and dot) when its fast path is taken
  // (face_transmittance.h, stroke_transmittance.h); nullopt otherwise.
  const std::optional<LinearRgb>& transmittance_color() const { return rasterizer_.face_color(); }
  const std::optional<LinearRgb>& stroke_transmittance_color() const {
    return rasterizer_.stroke_color();
  }

  // The whole pipeline for one frame. `framebuffer` is (re)allocated to the scene's size if it
  // has another size; `with_depth` asks for its depth plane (the EXR Z channel). `threads` > 1
  // projects and draws this one frame on that many threads (for a single frame, or fewer frames
  // than cores); the picture is the same for any count.
  // Once *cancel is true (cancel may be null) no new tile starts and it returns false: the
  // framebuffer then holds part of the frame (an interrupted long frame, Python's Ctrl-C);
  // true when the frame is whole.
  bool render(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer,
              bool with_depth = false, int threads = 1,
              const std::atomic<bool>* cancel = nullptr) const;

  // The stages, for tests, benchmarks and the vector writer: the frame's draw list (kAny: in
  // scene order when the order does not change the picture), then its raster.
  void project(int frame, FrameWorkspace& workspace, DrawOrder order = DrawOrder::kDepth,
               int threads = 1) const {
    items_.build(frame, workspace.list, order, threads);
  }
  void rasterize(FrameWorkspace& workspace, Framebuffer& framebuffer, int threads = 1,
                 const std::atomic<bool>* cancel = nullptr) const {
    rasterizer_.draw(workspace.list, workspace.raster, framebuffer, threads, cancel);
  }

 private:
  FrameRasterizer::OneColors colors_;
  DrawItems items_;
  FrameRasterizer rasterizer_;
};

}  // namespace ndr
