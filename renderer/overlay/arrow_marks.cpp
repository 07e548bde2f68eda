#include <ndrender/overlay/arrow_marks.h>
#include <ndrender/projection/view_transform.h>

#include <algorithm>
#include <cmath>

namespace ndr {

namespace {

PixelRect bounds(const std::vector<OverlayMark::Point>& points, double pad, int width, int height) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const OverlayMark::Point& p : points) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const auto cx = [&](double v) { return static_cast<int>(std::clamp(v, 0.0, double(width))); };
  const auto cy = [&](double v) { return static_cast<int>(std::clamp(v, 0.0, double(height))); };
  return {cx(std::floor(x0 - pad)), cy(std::floor(y0 - pad)), cx(std::ceil(x1 + pad)),
          cy(std::ceil(y1 + pad))};
}

}  // namespace

std::vector<FrameArrow> frame_arrows(const DrawList& list, int frame, const LinearRgb& text_color) {
  const DrawItems& items = *list.items;
  const Scene& scene = items.scene();
  const double k = scene.overlay.pixel_scale;
  std::vector<FrameArrow> out;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    if (object.arrows.empty()) continue;
    const AffineMap view = view_from_object(scene, object, frame);
    for (std::size_t i = 0; i < object.arrows.size(); ++i) {
      const ObjectArrow& a = object.arrows[i];
      const auto pixel = [&](const std::vector<double>& p) -> std::optional<Eigen::Vector2d> {
        const Eigen::VectorXd v = view(Eigen::Map<const Eigen::VectorXd>(p.data(), p.size()));
        const auto projected = items.chain().project(v);
        if (!projected) return std::nullopt;
        const Eigen::Vector2d px = items.framing().pixel_from_image(projected->image);
        if (!px.allFinite()) return std::nullopt;
        return px;
      };
      const auto tail = pixel(a.from), tip = pixel(a.to);
      if (!tail || !tip) continue;
      FrameArrow f;
      f.object = static_cast<int>(o);
      f.index = static_cast<int>(i);
      f.ax = tail->x();
      f.ay = tail->y();
      f.bx = tip->x();
      f.by = tip->y();
      f.width = a.width * k;
      f.head_length = (6 + 4 * a.width) * k;
      f.head_width = 0.8 * f.head_length;
      f.color = a.color_given ? LinearRgb{a.r, a.g, a.b} : text_color;
      f.z = a.z;
      out.push_back(f);
    }
  }
  return out;
}

void append_arrow_marks(const FrameArrow& a, int width, int height, std::vector<OverlayMark>& out) {
  const double dx = a.bx - a.ax, dy = a.by - a.ay;
  const double length = std::hypot(dx, dy);
  if (!(length > 1e-9)) return;
  const double ux = dx / length, uy = dy / length;
  const double scale = std::min(1.0, length / a.head_length);
  const double head = a.head_length * scale, half = 0.5 * a.head_width * scale;
  const double bx = a.bx - ux * head, by = a.by - uy * head;  // the head's base
  OverlayMark shaft;
  shaft.kind = OverlayMark::kLines;
  shaft.color = a.color;
  shaft.size = a.width;
  shaft.z = a.z;
  // Into the head, so that no gap shows; the round cap stays inside the head.
  const double end = std::max(0.0, length - 0.8 * head);
  shaft.segments.push_back({a.ax, a.ay, a.ax + ux * end, a.ay + uy * end});
  shaft.box =
      bounds({{a.ax, a.ay}, {a.ax + ux * end, a.ay + uy * end}}, a.width + 1, width, height);
  if (end > 0) out.push_back(std::move(shaft));
  OverlayMark tip;
  tip.kind = OverlayMark::kPolygon;
  tip.color = a.color;
  tip.z = a.z;
  tip.points = {{a.bx, a.by}, {bx - uy * half, by + ux * half}, {bx + uy * half, by - ux * half}};
  tip.box = bounds(tip.points, 2, width, height);
  out.push_back(std::move(tip));
}

}  // namespace ndr
