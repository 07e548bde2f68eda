#include "render/frame_renderer.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "render/depth_cue.h"
#include "render/line_rasterizer.h"

namespace ndr {

namespace {
StrokeEnd stroke_end(const PixelPoint& p, const Rgba& color) {
  return {p.x, p.y, color, static_cast<float>(p.depth)};
}
}  // namespace

FrameRenderer::FrameRenderer(const Scene& scene, const FramingOptions& framing_options)
    : scene_(scene),
      chain_(scene.camera, scene.dim),
      framing_(fit_framing(scene, chain_, framing_options)),
      trails_(scene, chain_, framing_) {
  check_image_size(scene.image.width, scene.image.height);
  const int quality = scene.image.antialias;
  std::uint64_t items = 0;
  for (const SceneObject& object : scene.objects) {
    ObjectProfiles p{CoverageProfile(0.5f * object.style.edge_width_px, quality),
                     CoverageProfile(object.style.vertex_radius_px, quality), {}};
    for (const Trail& trail : object.trails) p.trails.emplace_back(trail.dot_radius_px, quality);
    profiles_.push_back(std::move(p));
    item_offsets_.push_back(static_cast<std::uint32_t>(items));
    items += object.mesh.edges.size() + static_cast<std::uint64_t>(object.mesh.vertices.cols());
  }
  if (items > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError("scene '" + scene.name + "': " + std::to_string(items) +
                     " edges and vertices are more than one frame can draw (the limit is 2^32 − 1)");
  }
  item_offsets_.push_back(static_cast<std::uint32_t>(items));
}

Rgba FrameRenderer::background() const {
  const ImageSettings& im = scene_.image;
  return premultiplied(im.background, std::clamp(im.background_alpha, 0.0f, 1.0f));
}

void FrameRenderer::render(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer, bool with_depth) const {
  if (framebuffer.width() != scene_.image.width || framebuffer.height() != scene_.image.height ||
      framebuffer.has_depth() != with_depth) {
    framebuffer = Framebuffer(scene_.image.width, scene_.image.height, with_depth);
  }
  project(frame, workspace);
  framebuffer.clear(background());
  rasterize(frame, workspace, framebuffer);
}

void FrameRenderer::project(int frame, FrameWorkspace& workspace) const {
  workspace.geometry.compute(scene_, chain_, framing_, frame);  // times are in frames
  sort_draw_order(workspace);
}

void FrameRenderer::sort_draw_order(FrameWorkspace& workspace) const {
  auto& order = workspace.draw_order;
  order.clear();
  const FrameGeometry& geometry = workspace.geometry;
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const SceneObject& object = scene_.objects[o];
    const std::uint32_t first = item_offsets_[o];
    for (std::size_t e = 0; e < object.mesh.edges.size(); ++e) {
      if (const auto s = geometry.edge(scene_, chain_, framing_, o, e, workspace.scratch)) {
        order.emplace_back(static_cast<float>(0.5 * (s->a.depth + s->b.depth)), first + static_cast<std::uint32_t>(e));
      }
    }
    if (object.style.vertex_radius_px > 0) {
      const auto vertices = geometry.vertices(o);
      const auto vertex_first = first + static_cast<std::uint32_t>(object.mesh.edges.size());
      for (std::size_t v = 0; v < vertices.size(); ++v) {
        if (vertices[v].visible) {
          order.emplace_back(static_cast<float>(vertices[v].point.depth), vertex_first + static_cast<std::uint32_t>(v));
        }
      }
    }
  }
  // Far to near; equal depths in scene order, so the order is a function of the frame alone.
  std::sort(order.begin(), order.end(), [](const auto& p, const auto& q) {
    return p.first > q.first || (p.first == q.first && p.second < q.second);
  });
}

void FrameRenderer::draw_trails(int frame, Framebuffer& framebuffer) const {
  for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
    const SceneObject& object = scene_.objects[o];
    for (int t = 0; t < static_cast<int>(object.trails.size()); ++t) {
      const Trail& trail = object.trails[t];
      if (trail.dot_radius_px <= 0) continue;
      const Rgba color = premultiplied(trail.color, std::clamp(object.style.opacity, 0.0f, 1.0f));
      trails_.for_each_dot(scene_, o, t, frame, [&](const PixelPoint& p) {
        draw_dot(framebuffer, profiles_[o].trails[t], stroke_end(p, color));
      });
    }
  }
}

void FrameRenderer::rasterize(int frame, FrameWorkspace& workspace, Framebuffer& framebuffer) const {
  draw_trails(frame, framebuffer);
  const FrameGeometry& geometry = workspace.geometry;
  for (const auto& [key, item] : workspace.draw_order) {
    // The object owning the item: the last offset ≤ item (few objects, so a short search).
    const int o = static_cast<int>(std::upper_bound(item_offsets_.begin(), item_offsets_.end(), item) -
                                   item_offsets_.begin()) - 1;
    const SceneObject& object = scene_.objects[o];
    const ObjectStyle& style = object.style;
    const std::size_t local = item - item_offsets_[o];
    if (local < object.mesh.edges.size()) {
      const auto s = geometry.edge(scene_, chain_, framing_, o, local, workspace.scratch);
      NDR_DCHECK(s);  // sort_draw_order lists only edges with a visible part
      if (!s) continue;
      draw_stroke(framebuffer, profiles_[o].edge,
                  stroke_end(s->a, depth_cued_color(style.edge_color, style, framing_.depth_fraction(s->a.depth))),
                  stroke_end(s->b, depth_cued_color(style.edge_color, style, framing_.depth_fraction(s->b.depth))));
    } else {
      const PixelPoint& p = geometry.vertices(o)[local - object.mesh.edges.size()].point;
      draw_dot(framebuffer, profiles_[o].vertex,
               stroke_end(p, depth_cued_color(style.vertex_color, style, framing_.depth_fraction(p.depth))));
    }
  }
}

}  // namespace ndr
