#include <ndrender/raster/compositor.h>
#include <ndrender/raster/line_rasterizer.h>

namespace ndr {

void begin_tile(const TileInput& in, Framebuffer& framebuffer, bool restore, bool mark_whole,
                bool marked) {
  const PixelRect& rect = in.job.rect;
  if (in.job.first_pass && restore) framebuffer.restore(rect.x0, rect.y0, rect.x1, rect.y1);
  if (mark_whole) framebuffer.mark_dirty(rect.x0, rect.y0, rect.x1, rect.y1);
  if (!in.job.first_pass) return;
  const int width = framebuffer.width(), height = framebuffer.height();
  for (const std::uint32_t i : in.bins.tile_dots[in.job.tile]) {
    const TrailDot& dot = in.list.trail_dots[i];
    if (const auto s = prepare_stroke(width, height, *dot.profile, dot.centre, dot.centre))
      fill_stroke(framebuffer, *dot.profile, *s, rect, marked);
  }
}

void OrderedCompositor::draw_tile(const TileInput& in, Framebuffer& framebuffer,
                                  CompositorBuffers&) const {
  const std::size_t dots = in.job.first_pass ? in.bins.tile_dots[in.job.tile].size() : 0;
  const TileStrokes strokes = in.strokes();
  const bool marked = dots + strokes.count() > mark_tile_strokes(in.bins.grid);
  begin_tile(in, framebuffer, true, marked, marked);
  strokes.for_each(in.scratch,
                   [&](std::uint32_t, const PreparedStroke& s, const CoverageProfile& profile) {
                     fill_stroke(framebuffer, profile, s, in.job.rect, marked);
                   });
}

}  // namespace ndr
