#include "render/line_rasterizer.h"

#include <algorithm>
#include <cmath>

namespace ndr {

namespace {

Rgba lerp(const Rgba& p, const Rgba& q, float t) {
  return {p.r + t * (q.r - p.r), p.g + t * (q.g - p.g), p.b + t * (q.b - p.b), p.a + t * (q.a - p.a)};
}

// Liang–Barsky: shrinks [t0, t1] to the part of a + t·(b − a) inside [lo, hi] along one axis.
bool clip_axis(double a, double delta, double lo, double hi, double& t0, double& t1) {
  if (delta == 0) return a >= lo && a <= hi;  // parallel to the boundaries: all in or all out
  double ta = (lo - a) / delta, tb = (hi - a) / delta;
  if (ta > tb) std::swap(ta, tb);
  t0 = std::max(t0, ta);
  t1 = std::min(t1, tb);
  return t0 <= t1;
}

struct Segment {
  float ax, ay, dx, dy;
  float inv_length2;  // 0 for a dot: every pixel's nearest point is a
  Rgba c0, dc;        // colour at a, and its change to b
  float z0, dz;
};

template <bool kGradient, bool kDepth>
void fill_rows(Framebuffer& fb, const CoverageProfile& profile, const Segment& s) {
  const float reach = profile.reach();
  const float reach2 = profile.reach_squared();
  const float bx = s.ax + s.dx, by = s.ay + s.dy;
  const int width = fb.width();
  // Rows whose centre j + ½ lies within the reach of the segment's y extent.
  const int row_lo = std::max(0, static_cast<int>(std::ceil(std::min(s.ay, by) - reach - 0.5f)));
  const int row_hi = std::min(fb.height() - 1, static_cast<int>(std::floor(std::max(s.ay, by) + reach - 0.5f)));
  const float du = s.dx * s.inv_length2;  // change of the parameter per pixel step in x
  for (int j = row_lo; j <= row_hi; ++j) {
    const float cy = j + 0.5f;
    // The segment's x extent inside the slab |y − cy| ≤ reach, grown by the reach.
    float x_lo, x_hi;
    if (s.dy == 0.0f) {
      x_lo = std::min(s.ax, bx);
      x_hi = std::max(s.ax, bx);
    } else {
      float ta = (cy - reach - s.ay) / s.dy, tb = (cy + reach - s.ay) / s.dy;
      if (ta > tb) std::swap(ta, tb);
      ta = std::max(ta, 0.0f);
      tb = std::min(tb, 1.0f);
      if (ta > tb) continue;
      const float xa = s.ax + ta * s.dx, xb = s.ax + tb * s.dx;
      x_lo = std::min(xa, xb);
      x_hi = std::max(xa, xb);
    }
    const int col_lo = std::max(0, static_cast<int>(std::ceil(x_lo - reach - 0.5f)));
    const int col_hi = std::min(width - 1, static_cast<int>(std::floor(x_hi + reach - 0.5f)));
    if (col_lo > col_hi) continue;

    float* pixel = fb.pixel(col_lo, j);
    float* zrow = kDepth ? fb.depth_row(j) : nullptr;
    const float ry = cy - s.ay;
    float rx = col_lo + 0.5f - s.ax;
    float u = (rx * s.dx + ry * s.dy) * s.inv_length2;
    for (int i = col_lo; i <= col_hi; ++i, rx += 1.0f, u += du, pixel += 4) {
      const float t = std::clamp(u, 0.0f, 1.0f);
      const float ex = rx - t * s.dx, ey = ry - t * s.dy;
      const float d2 = ex * ex + ey * ey;
      if (d2 >= reach2) continue;
      const float coverage = profile.at_squared(d2);
      const Rgba c = kGradient ? Rgba{s.c0.r + t * s.dc.r, s.c0.g + t * s.dc.g, s.c0.b + t * s.dc.b,
                                      s.c0.a + t * s.dc.a}
                               : s.c0;
      composite_over(pixel, {c.r * coverage, c.g * coverage, c.b * coverage, c.a * coverage});
      if constexpr (kDepth) {
        if (coverage > 0.0f && c.a > 0.0f) zrow[i] = std::min(zrow[i], s.z0 + t * s.dz);
      }
    }
  }
}

}  // namespace

void draw_stroke(Framebuffer& fb, const CoverageProfile& profile, const StrokeEnd& a, const StrokeEnd& b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return;
  // Clip to the picture grown by the reach: nothing outside it can touch a pixel centre.
  const double grow = profile.reach() + 1.0;
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (!clip_axis(a.x, dx, -grow, fb.width() + grow, t0, t1)) return;
  if (!clip_axis(a.y, dy, -grow, fb.height() + grow, t0, t1)) return;

  Segment s;
  s.ax = static_cast<float>(a.x + t0 * dx);
  s.ay = static_cast<float>(a.y + t0 * dy);
  s.dx = static_cast<float>((t1 - t0) * dx);
  s.dy = static_cast<float>((t1 - t0) * dy);
  const float length2 = s.dx * s.dx + s.dy * s.dy;
  // A segment shorter than 1/1000 px is drawn as a dot: its parameter carries no information.
  s.inv_length2 = length2 > 1e-6f ? 1.0f / length2 : 0.0f;
  const float f0 = static_cast<float>(t0), f1 = static_cast<float>(t1);
  s.c0 = lerp(a.color, b.color, f0);
  const Rgba c1 = lerp(a.color, b.color, f1);
  s.dc = {c1.r - s.c0.r, c1.g - s.c0.g, c1.b - s.c0.b, c1.a - s.c0.a};
  s.z0 = a.depth + f0 * (b.depth - a.depth);
  s.dz = (f1 - f0) * (b.depth - a.depth);

  const bool gradient = s.dc.r != 0 || s.dc.g != 0 || s.dc.b != 0 || s.dc.a != 0;
  if (fb.has_depth()) {
    gradient ? fill_rows<true, true>(fb, profile, s) : fill_rows<false, true>(fb, profile, s);
  } else {
    gradient ? fill_rows<true, false>(fb, profile, s) : fill_rows<false, false>(fb, profile, s);
  }
}

}  // namespace ndr
