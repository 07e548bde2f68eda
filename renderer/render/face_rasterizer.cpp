#include "render/face_rasterizer.h"

#include <algorithm>
#include <cmath>

namespace ndr {

std::optional<PreparedFace> prepare_face(std::span<const PixelPoint> polygon, int width, int height,
                                         const Framing& framing, const Rgba& near_color,
                                         const Rgba& far_color, std::vector<FaceSide>& sides) {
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
    sides.push_back({static_cast<float>(nx), static_cast<float>(ny),
                     static_cast<float>(-(nx * p.x + ny * p.y))});
  }
  f.side_count = static_cast<std::uint32_t>(sides.size()) - f.first_side;
  // Depth plane: least squares over the corners, about their mean.
  double mx = 0, my = 0, md = 0;
  for (const PixelPoint& p : polygon) mx += p.x, my += p.y, md += p.depth;
  mx /= n, my /= n, md /= n;
  double sxx = 0, sxy = 0, syy = 0, sxd = 0, syd = 0;
  for (const PixelPoint& p : polygon) {
    const double x = p.x - mx, y = p.y - my, d = p.depth - md;
    sxx += x * x, sxy += x * y, syy += y * y, sxd += x * d, syd += y * d;
  }
  const double det = sxx * syy - sxy * sxy;
  double gx = 0, gy = 0;
  if (det > 1e-12 * (sxx + syy) * (sxx + syy)) {
    gx = (sxd * syy - syd * sxy) / det;
    gy = (syd * sxx - sxd * sxy) / det;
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

void fill_face(const PreparedFace& f, const FaceSide* sides, const PixelRect& clip,
               FragmentBuffer& out) {
  const int row_lo = std::max(clip.y0, static_cast<int>(std::ceil(f.y0 - 0.5f)));
  const int row_hi = std::min(clip.y1 - 1, static_cast<int>(std::floor(f.y1 - 0.5f)));
  const FaceSide* end = sides + f.first_side + f.side_count;
  const Rgba& cn = f.near_color;
  const Rgba dc{f.far_color.r - cn.r, f.far_color.g - cn.g, f.far_color.b - cn.b,
                f.far_color.a - cn.a};
  for (int j = row_lo; j <= row_hi; ++j) {
    const float cy = j + 0.5f;
    // The pixel centres x where every side's factor is > 0 (s_i > −½), within the clip.
    float x_lo = std::max(f.x0, clip.x0 + 0.5f);
    float x_hi = std::min(f.x1, clip.x1 - 0.5f);
    for (const FaceSide* s = sides + f.first_side; s < end; ++s) {
      const float rest = s->ny * cy + s->c + 0.5f;  // s + ½ = nx·x + rest
      if (s->nx > 1e-6f) {
        x_lo = std::max(x_lo, -rest / s->nx);
      } else if (s->nx < -1e-6f) {
        x_hi = std::min(x_hi, -rest / s->nx);
      } else if (rest <= 0.0f) {
        x_hi = x_lo - 1;  // a horizontal side with this scanline outside it
      }
    }
    if (!(x_lo <= x_hi)) continue;
    // One pixel more on each side for rounding; the coverage decides.
    const int lo = std::max(clip.x0, static_cast<int>(std::ceil(x_lo - 0.5f)) - 1);
    const int hi = std::min(clip.x1 - 1, static_cast<int>(std::floor(x_hi - 0.5f)) + 1);
    // The interior: where every side's s ≥ ½ (coverage 1), shrunk by a pixel for rounding.
    float in_lo = x_lo, in_hi = x_hi;
    for (const FaceSide* s = sides + f.first_side; s < end; ++s) {
      const float rest = s->ny * cy + s->c - 0.5f;  // s − ½ = nx·x + rest
      if (s->nx > 1e-6f) {
        in_lo = std::max(in_lo, -rest / s->nx);
      } else if (s->nx < -1e-6f) {
        in_hi = std::min(in_hi, -rest / s->nx);
      } else if (rest < 0.0f) {
        in_hi = in_lo - 1;
      }
    }
    const int inner_lo = in_lo <= in_hi ? static_cast<int>(std::ceil(in_lo - 0.5f)) + 1 : hi + 1;
    const int inner_hi = in_lo <= in_hi ? static_cast<int>(std::floor(in_hi - 0.5f)) - 1 : hi;
    for (int i = lo; i <= hi; ++i) {
      const float cx = i + 0.5f;
      float coverage = 1.0f;
      if (i < inner_lo || i > inner_hi)
        for (const FaceSide* s = sides + f.first_side; s < end; ++s)
          coverage *= std::clamp(s->nx * cx + s->ny * cy + s->c + 0.5f, 0.0f, 1.0f);
      if (!(coverage > 0.0f)) continue;
      const float depth = f.d0 + f.ddx * cx + f.ddy * cy;
      const float t = std::clamp(f.f0 + f.fdx * cx + f.fdy * cy, 0.0f, 1.0f);
      out.add(i, j, (cn.r + t * dc.r) * coverage, (cn.g + t * dc.g) * coverage,
              (cn.b + t * dc.b) * coverage, (cn.a + t * dc.a) * coverage, depth);
    }
  }
}

}  // namespace ndr
