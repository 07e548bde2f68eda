#include "render/stroke_transmittance.h"

#include <cstddef>

namespace ndr {

namespace {
bool same(const LinearRgb& p, const LinearRgb& q) { return p.r == q.r && p.g == q.g && p.b == q.b; }
}  // namespace

std::optional<LinearRgb> one_stroke_color(const Scene& scene) {
  std::optional<LinearRgb> color;
  for (const SceneObject& object : scene.objects) {
    const ObjectStyle& style = object.style;
    // kHue mixes toward depth_color by k = strength·f (depth_cue.h): the colour stays a stroke's
    // only when k is 0 or the two colours are equal.
    const bool hue = style.depth_cue == DepthCue::kHue && style.depth_cue_strength > 0;
    const auto add = [&](const LinearRgb& c) {
      if (hue && !same(c, style.depth_color)) return false;
      if (!color) color = c;
      return same(*color, c);
    };
    const auto add_all = [&](const std::vector<LinearRgb>& per_item, const LinearRgb& common) {
      if (per_item.empty()) return add(common);
      for (const LinearRgb& c : per_item)
        if (!add(c)) return false;
      return true;
    };
    // The rasteriser's draw list (FrameRenderer::collect_draw_order): every edge, and vertex dots
    // when they have a radius.
    if (!object.mesh.edges.empty() && !add_all(object.edge_colors, style.edge_color))
      return std::nullopt;
    const bool dots = style.vertex_radius_px > 0 || !object.vertex_radii_px.empty();
    if (dots && object.mesh.vertices.cols() > 0 &&
        !add_all(object.vertex_colors, style.vertex_color))
      return std::nullopt;
  }
  return color;
}

void resolve_stroke_transmittance(float* plane, Framebuffer& framebuffer, const PixelRect& rect,
                                  const LinearRgb& color) {
  const std::size_t width = static_cast<std::size_t>(framebuffer.width());
  float* const pixels = framebuffer.data();
  for (int y = rect.y0; y < rect.y1; ++y) {
    float* const t_row = plane + std::size_t(y) * width;
    float* const row = pixels + 4 * std::size_t(y) * width;
    for (int x = rect.x0; x < rect.x1; ++x) {
      const float t = t_row[x];
      if (t == 1.0f) continue;
      float* p = row + 4 * std::size_t(x);
      const float covered = 1.0f - t;
      p[0] = color.r * covered + p[0] * t;
      p[1] = color.g * covered + p[1] * t;
      p[2] = color.b * covered + p[2] * t;
      p[3] = covered + p[3] * t;
      t_row[x] = 1.0f;
    }
  }
}

}  // namespace ndr
