#include <cairo.h>
#include <ndrender/core/error.h>
#include <ndrender/core/srgb.h>
#include <ndrender/overlay/cairo_deleters.h>
#include <ndrender/overlay/overlay_raster.h>
#include <ndrender/scene/color_map.h>

#include <memory>
#include <string>

namespace ndr {

void draw_overlay(const std::vector<OverlayMark>& marks, Framebuffer& framebuffer) {
  std::vector<LinearRgb> row_colors;
  for (const OverlayMark& m : marks) {
    const PixelRect& b = m.box;
    const int w = std::min(b.x1, framebuffer.width()) - b.x0;
    const int h = std::min(b.y1, framebuffer.height()) - b.y0;
    if (w <= 0 || h <= 0 || b.x0 < 0 || b.y0 < 0 || !(m.alpha > 0)) continue;
    std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter> surface(
        cairo_image_surface_create(CAIRO_FORMAT_A8, w, h));
    {
      std::unique_ptr<cairo_t, CairoContextDeleter> cr(cairo_create(surface.get()));
      cairo_translate(cr.get(), -b.x0, -b.y0);
      cairo_set_source_rgba(cr.get(), 0, 0, 0, 1);
      draw_overlay_mark(cr.get(), m);
      throw_if_drawing_failed(cr.get(), "the overlay");
    }
    cairo_surface_flush(surface.get());
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    if (m.kind == OverlayMark::kColorBar) {
      // The map at each row's centre: low at the bottom of the bar, high at its top.
      row_colors.resize(static_cast<std::size_t>(h));
      for (int y = 0; y < h; ++y) {
        const double centre = b.y0 + y + 0.5;
        row_colors[y] = sample_color_map(m.map, (m.y + m.h - centre) / m.h);
      }
    }
    framebuffer.mark_dirty(b.x0, b.y0, b.x0 + w, b.y0 + h);
    for (int y = 0; y < h; ++y) {
      const unsigned char* coverage = data + static_cast<std::ptrdiff_t>(y) * stride;
      float* out = framebuffer.pixel(b.x0, b.y0 + y);
      const LinearRgb& c = m.kind == OverlayMark::kColorBar ? row_colors[y] : m.color;
      const float encoded[3] = {srgb_encode(c.r), srgb_encode(c.g), srgb_encode(c.b)};
      for (int x = 0; x < w; ++x, out += 4) {
        if (coverage[x] == 0) continue;
        const float a = m.alpha * (coverage[x] / 255.0f);
        if (out[3] >= 1.0f) {  // an opaque pixel: blended as a viewer does (above)
          out[0] = srgb_decode(a * encoded[0] + (1.0f - a) * srgb_encode(out[0]));
          out[1] = srgb_decode(a * encoded[1] + (1.0f - a) * srgb_encode(out[1]));
          out[2] = srgb_decode(a * encoded[2] + (1.0f - a) * srgb_encode(out[2]));
        } else {
          composite_over(out, Rgba{c.r * a, c.g * a, c.b * a, a});
        }
      }
    }
  }
}

}  // namespace ndr
