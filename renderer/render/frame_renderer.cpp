#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/overlay/overlay_prepare.h>
#include <ndrender/overlay/overlay_raster.h>
#include <ndrender/render/frame_renderer.h>

namespace ndr {

FrameRenderer::FrameRenderer(const Scene& scene, const FramingOptions& framing_options,
                             FastPaths fast_paths, const RasterKernels* kernels)
    : colors_(FrameRasterizer::one_colors(scene, fast_paths)),
      items_(scene, framing_options, colors_.strokes.has_value(), fast_paths == FastPaths::kAll),
      rasterizer_(scene, colors_, kernels ? *kernels : raster_kernels()) {
  prepare_overlay(scene);  // the font, and the LaTeX texts typeset in one run
}

bool FrameRenderer::render(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer,
                           bool with_depth, int threads, const std::atomic<bool>* cancel) const {
  const ImageSettings& image = scene().image;
  if (framebuffer.width() != image.width || framebuffer.height() != image.height ||
      framebuffer.has_depth() != with_depth) {
    // Filled with the background once: the first frame's clear then has nothing to do.
    framebuffer = Framebuffer(image.width, image.height, with_depth, background());
  }
  project(frame, workspace, DrawOrder::kAny, threads);  // poses at t → view → chain → framing
  rasterize(workspace, framebuffer, threads, cancel);   // background, trails, edges, dots, faces
  if (cancel && cancel->load()) return false;
  if (scene().has_overlay()) draw_overlay(overlay_marks(workspace.list, frame), framebuffer);
  return true;
}

}  // namespace ndr
