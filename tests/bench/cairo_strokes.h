#pragma once
// cairo_strokes(renderer, frame): one frame of a scene as cairo is given it by the benchmarks
// that compare the rasteriser with cairo (bench_render, cairo_frames): the frame projected by
// ndrender's FrameRenderer (pose, view, chain, framing, depth sort), then each trail dot, edge and
// vertex dot in ndrender's drawing order as a pixel stroke with one sRGB colour (the depth cue at
// the edge's mean depth: ndrender interpolates it along the edge, cairo gets one colour).
// cairo_draw(cr, scene, strokes) paints the background and strokes them, round caps, one
// cairo_stroke() per segment and one cairo_arc() + cairo_fill() per dot.

#include <cairo.h>
#include <ndrender/core/srgb.h>
#include <ndrender/raster/depth_cue.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ndr::bench {

// What cairo draws: the same strokes in the same order, in pixels, with sRGB colours.
struct CairoStroke {
  double x0, y0, x1, y1;
  double r, g, b, a;
  double width;  // 0: a dot of radius `radius`
  double radius;
};

inline double to_srgb(float linear_premultiplied, float alpha) {
  return srgb_encode(alpha > 0 ? linear_premultiplied / alpha : 0.0f);
}

inline std::vector<CairoStroke> cairo_strokes(const FrameRenderer& renderer, int frame) {
  const Scene& scene = renderer.scene();
  FrameWorkspace ws;
  renderer.project(frame, ws);
  std::vector<CairoStroke> out;
  const Framing& framing = renderer.framing();
  auto colour = [&](CairoStroke& s, const Rgba& c) {
    s.r = to_srgb(c.r, c.a), s.g = to_srgb(c.g, c.a), s.b = to_srgb(c.b, c.a), s.a = c.a;
  };
  // Trails first, as ndrender draws them.
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    for (const Trail& trail : scene.objects[o].trails) {
      const int every = std::max(1, trail.every);
      for (std::uint32_t v : trail.vertices) {
        for (int k = 0; k <= frame; k += every) {
          FrameWorkspace past;
          renderer.project(k, past);
          const PixelVertex& p = past.list.geometry.vertices(o)[v];
          if (!p.visible) continue;
          CairoStroke s{p.point.x, p.point.y, p.point.x, p.point.y, 0,
                        0,         0,         0,         0,         trail.dot_radius_px};
          colour(s, premultiplied(trail.color, scene.objects[o].style.opacity));
          out.push_back(s);
        }
      }
    }
  }
  std::vector<std::uint32_t> offsets;
  std::uint32_t total = 0;
  for (const SceneObject& o : scene.objects) {
    offsets.push_back(total);
    total += static_cast<std::uint32_t>(o.mesh.edges.size() + o.mesh.vertices.cols());
  }
  offsets.push_back(total);
  std::vector<double> scratch;
  for (const auto& [key, item] : ws.list.draw_order) {
    const int o =
        static_cast<int>(std::upper_bound(offsets.begin(), offsets.end(), item) - offsets.begin()) -
        1;
    const SceneObject& object = scene.objects[o];
    const std::size_t local = item - offsets[o];
    if (local < object.mesh.edges.size()) {
      const auto seg = ws.list.geometry.edge(scene, renderer.chain(), framing, o, local, scratch);
      if (!seg) continue;
      CairoStroke s{seg->a.x, seg->a.y, seg->b.x, seg->b.y, 0, 0, 0, 0, object.style.edge_width_px,
                    0};
      colour(s, depth_cued_color(object.style.edge_color, object.style,
                                 framing.depth_fraction(0.5 * (seg->a.depth + seg->b.depth))));
      out.push_back(s);
    } else {
      const PixelPoint& p = ws.list.geometry.vertices(o)[local - object.mesh.edges.size()].point;
      CairoStroke s{p.x, p.y, p.x, p.y, 0, 0, 0, 0, 0, object.style.vertex_radius_px};
      colour(s, depth_cued_color(object.style.vertex_color, object.style,
                                 framing.depth_fraction(p.depth)));
      out.push_back(s);
    }
  }
  return out;
}

inline void cairo_draw(cairo_t* cr, const Scene& scene, const std::vector<CairoStroke>& strokes) {
  const LinearRgb bg = scene.image.background;
  cairo_set_source_rgb(cr, srgb_encode(bg.r), srgb_encode(bg.g), srgb_encode(bg.b));
  cairo_paint(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const CairoStroke& s : strokes) {
    cairo_set_source_rgba(cr, s.r, s.g, s.b, s.a);
    if (s.width > 0) {
      cairo_set_line_width(cr, s.width);
      cairo_move_to(cr, s.x0, s.y0);
      cairo_line_to(cr, s.x1, s.y1);
      cairo_stroke(cr);
    } else {
      cairo_arc(cr, s.x0, s.y0, s.radius, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
}

}  // namespace ndr::bench
