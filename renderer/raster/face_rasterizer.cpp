#include <ndrender/raster/face_rasterizer.h>

#include <algorithm>
#include <cmath>

namespace ndr {

namespace {

// The least-squares plane v ≈ mean + gx·(x − x̄) + gy·(y − ȳ) through the values at the corners,
// x̄, ȳ the corners' mean (flat, gx = gy = 0, when the corners are nearly on a line).
struct CornerPlane {
  double mean = 0, gx = 0, gy = 0;
};

template <class Value>
CornerPlane corner_plane(std::span<const PixelPoint> polygon, double mx, double my, Value value) {
  const std::size_t n = polygon.size();
  CornerPlane plane;
  for (std::size_t i = 0; i < n; ++i) plane.mean += value(i);
  plane.mean /= n;
  double sxx = 0, sxy = 0, syy = 0, sxv = 0, syv = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = polygon[i].x - mx, y = polygon[i].y - my, v = value(i) - plane.mean;
    sxx += x * x, sxy += x * y, syy += y * y, sxv += x * v, syv += y * v;
  }
  const double det = sxx * syy - sxy * sxy;
  if (det > 1e-12 * (sxx + syy) * (sxx + syy)) {
    plane.gx = (sxv * syy - syv * sxy) / det;
    plane.gy = (syv * sxx - sxv * sxy) / det;
  }
  return plane;
}

}  // namespace

std::optional<PreparedFace> prepare_face(std::span<const PixelPoint> polygon, int width, int height,
                                         const Framing& framing, const Rgba& near_color,
                                         const Rgba& far_color, std::vector<FaceSide>& sides,
                                         std::span<const float> shades) {
  const std::size_t n = polygon.size();
  if (n < 3) return std::nullopt;
  // Twice the signed area (shoelace), about the first corner for precision; its sign says which
  // way the corners turn.
  double area2 = 0;
  double lo_x = polygon[0].x, hi_x = lo_x, lo_y = polygon[0].y, hi_y = lo_y;
  for (std::size_t i = 0; i < n; ++i) {
    const PixelPoint& p = polygon[i];
    const PixelPoint& q = polygon[(i + 1) % n];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.depth)) return std::nullopt;
    area2 +=
        (p.x - polygon[0].x) * (q.y - polygon[0].y) - (q.x - polygon[0].x) * (p.y - polygon[0].y);
    lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  }
  if (!(std::abs(area2) > 1e-9)) return std::nullopt;
  PreparedFace f;
  f.x0 = static_cast<float>(std::max(lo_x - 0.5, 0.0));
  f.y0 = static_cast<float>(std::max(lo_y - 0.5, 0.0));
  f.x1 = static_cast<float>(std::min(hi_x + 0.5, static_cast<double>(width)));
  f.y1 = static_cast<float>(std::min(hi_y + 0.5, static_cast<double>(height)));
  if (!(f.x0 < f.x1 && f.y0 < f.y1)) return std::nullopt;
  // Sides, as lines relative to the picture (coordinates up to the clip-grown picture stay exact
  // enough in float: the corners of faces far outside are clipped by the span bounds anyway).
  const double turn = area2 > 0 ? 1.0 : -1.0;
  f.first_side = static_cast<std::uint32_t>(sides.size());
  for (std::size_t i = 0; i < n; ++i) {
    const PixelPoint& p = polygon[i];
    const PixelPoint& q = polygon[(i + 1) % n];
    const double dx = q.x - p.x, dy = q.y - p.y;
    const double length = std::hypot(dx, dy);
    if (!(length > 1e-9)) continue;  // a repeated corner
    // Inward normal: left of p→q when the corners turn counter-clockwise (area2 > 0, y down).
    const double nx = -dy / length * turn, ny = dx / length * turn;
    const float fx = static_cast<float>(nx);
    sides.push_back({fx, static_cast<float>(ny), static_cast<float>(-(nx * p.x + ny * p.y)),
                     std::abs(fx) > 1e-6f ? 1.0f / fx : 0.0f});
  }
  f.side_count = static_cast<std::uint32_t>(sides.size()) - f.first_side;
  // Depth plane, and with per-corner shades the shade plane: least squares over the corners.
  double mx = 0, my = 0;
  for (const PixelPoint& p : polygon) mx += p.x, my += p.y;
  mx /= n, my /= n;
  const CornerPlane depth =
      corner_plane(polygon, mx, my, [&](std::size_t i) { return polygon[i].depth; });
  const double md = depth.mean, gx = depth.gx, gy = depth.gy;
  if (shades.size() == 1) f.s0 = shades[0];
  if (shades.size() == n) {
    const CornerPlane shade =
        corner_plane(polygon, mx, my, [&](std::size_t i) { return double(shades[i]); });
    f.sdx = static_cast<float>(shade.gx);
    f.sdy = static_cast<float>(shade.gy);
    f.s0 = static_cast<float>(shade.mean - shade.gx * mx - shade.gy * my);
  }
  f.ddx = static_cast<float>(gx);
  f.ddy = static_cast<float>(gy);
  f.d0 = static_cast<float>(md - gx * mx - gy * my);
  f.depth = static_cast<float>(md);
  // The depth fraction is (d − near)/(far − near) before clamping (Framing::depth_fraction).
  const double range = framing.depth_far - framing.depth_near;
  if (range > 0) {
    f.f0 = static_cast<float>((md - gx * mx - gy * my - framing.depth_near) / range);
    f.fdx = static_cast<float>(gx / range);
    f.fdy = static_cast<float>(gy / range);
  }
  f.near_color = near_color;
  f.far_color = far_color;
  return f;
}

void fill_face(const PreparedFace& face, const FaceSide* sides, const PixelRect& clip,
               FragmentBuffer& out) {
  const PreparedFace f = face;  // a local copy: the fragments' stores cannot alias it
  const auto add = [&](int i, int j, float coverage) {
    if (!(coverage > 0.0f)) return;
    const FaceSample s = face_sample(f, i + 0.5f, j + 0.5f, coverage);
    out.add(i, j, s.r, s.g, s.b, s.a, s.depth);
  };
  scan_face(f, sides, clip, add, [&](int j, int lo, int hi) {
    for (int i = lo; i <= hi; ++i) add(i, j, 1.0f);
  });
}

}  // namespace ndr
