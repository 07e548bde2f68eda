#include <ndrender/raster/frame_rasterizer.h>

#include <algorithm>

namespace ndr {

FrameRasterizer::OneColors FrameRasterizer::one_colors(const Scene& scene, FastPaths fast_paths) {
  if (fast_paths == FastPaths::kNone) return {};
  // Lit faces take the faces' k-buffer (face_k_buffer.h) like faces of several colours.
  return {one_face_color(scene), one_stroke_color(scene), true};
}

FrameRasterizer::FrameRasterizer(const Scene& scene, const OneColors& colors,
                                 const RasterKernels& kernels)
    : colors_(colors), faces_strokes_over_(ordered_, kernels, colors.faces, !colors.k_buffer) {
  check_image_size(scene.image.width, scene.image.height);
  if (std::any_of(scene.objects.begin(), scene.objects.end(),
                  [](const SceneObject& o) { return o.draws_faces(); }))
    tile_ = kFaceTile;
  if (colors_.strokes) {
    strokes_.emplace(*colors_.strokes, kernels);
    faces_strokes_transmittance_.emplace(*strokes_, kernels, colors_.faces, !colors_.k_buffer);
  }
}

const Compositor& FrameRasterizer::compositor(const DrawList& list,
                                              const Framebuffer& framebuffer) const {
  // The strokes' transmittance needs no depth plane: with one (EXR), strokes draw "over".
  const bool stroke_planes = strokes_ && !framebuffer.has_depth();
  if (!list.faces.empty())
    return stroke_planes ? *faces_strokes_transmittance_ : faces_strokes_over_;
  if (stroke_planes) return *strokes_;
  return ordered_;
}

void FrameRasterizer::draw(const DrawList& list, RasterWorkspace& workspace,
                           Framebuffer& framebuffer, int threads,
                           const std::atomic<bool>* cancel) const {
  // Each tile first restores the pixels the framebuffer's previous frame drew there; a new
  // background makes every pixel dirty here, before the tiles start.
  framebuffer.set_background(list.items->background());
  if (list.dots_unsorted) {
    draw_dot_frame(list, workspace.dots, framebuffer, threads, cancel);
    return;
  }
  TileScheduler::run(list, compositor(list, framebuffer), tile_, workspace.bins, workspace.buffers,
                     framebuffer, threads, cancel);
}

}  // namespace ndr
