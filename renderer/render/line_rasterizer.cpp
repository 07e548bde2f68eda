#include "render/line_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ndr {

namespace {

Rgba lerp(const Rgba& p, const Rgba& q, float t) {
  return {p.r + t * (q.r - p.r), p.g + t * (q.g - p.g), p.b + t * (q.b - p.b),
          p.a + t * (q.a - p.a)};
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

// Four floats that the compiler keeps in one SIMD register (GCC/Clang vector extension): the
// premultiplied RGBA of one pixel.
using Float4 = float __attribute__((vector_size(16)));

inline Float4 load4(const float* p) {
  Float4 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, Float4 v) { __builtin_memcpy(p, &v, sizeof v); }

// "over" (framebuffer.h) of colour × coverage onto one pixel.
inline void blend(float* pixel, Float4 color, float coverage) {
  const Float4 src = color * coverage;
  store4(pixel, src + load4(pixel) * (1.0f - src[3]));
}

// The same, given the colour's alpha in all four lanes, written as
// dst + coverage·(colour − α·dst) = colour·coverage + dst·(1 − α·coverage): two operations fewer
// per pixel in the inner loops.
inline void blend(float* pixel, Float4 color, Float4 alpha, float coverage) {
  const Float4 dst = load4(pixel);
  store4(pixel, dst + (color - alpha * dst) * coverage);
}

inline Float4 broadcast_alpha(Float4 c) { return Float4{c[3], c[3], c[3], c[3]}; }

// A run of interior pixels (no depth plane): pixel k = 0 … n−1 at p + k·step floats, with table
// distance |d0 + k·dd| (CoverageProfile::Lookup units) and colour c0 + k·c_step, each blended as
// dst + cov·(c − α·dst). (Four pixels at a time with SSE and 4×4 transposes measured slower: the
// transposes cost more than the scalar arithmetic they replace.)
template <bool kGradient>
inline void interior_run(float* p, std::size_t step, int n, float d, float dd, Float4 c,
                         Float4 c_step, const CoverageProfile::Lookup& profile) {
  Float4 ca = broadcast_alpha(c);
  const Float4 ca_step = broadcast_alpha(c_step);
  for (int k = 0; k < n; ++k, d += dd, p += step) {
    blend(p, c, ca, profile.at_index_within_reach(std::abs(d)));
    if constexpr (kGradient) c += c_step, ca += ca_step;
  }
}

// floor and ceil to int for values of moderate size (callers clamp them first); std::floor
// would be a library call on baseline x86-64.
inline int floor_int(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i));
}
inline int ceil_int(float x) {
  const int i = static_cast<int>(x);
  return i + (x > static_cast<float>(i));
}

// Each row of the stroke is cut where the nearest point of the segment changes kind: where it is
// an end (the caps: distance to that end, one square root), and where it is inside the segment
// (the interior: distance to the line, linear in x — stepped by a constant, as are the colour and
// the depth). With u(x) the parameter of the nearest point of the whole line, the interior is
// 0 ≤ u ≤ 1, and the capsule lies inside the band |distance to the line| ≤ R and the slab
// −R/L ≤ u ≤ 1 + R/L; all four bounds are straight lines, so each row's span is a few
// multiply-adds. Rounding may put a pixel at u ≈ 0 on either side of a cut: both sides give the
// same distance there.
// kTransposed: the scanlines are columns instead of rows, and the stroke and clip arrive with x
// and y swapped. Steep strokes are drawn that way, so that every scanline holds at least
// 2R/√2 pixels and the per-scanline set-up is shared by as many pixels as possible.
template <bool kGradient, bool kDepth, bool kTransposed>
void fill_rows(Framebuffer& fb, const CoverageProfile& coverage_profile,
               const PreparedStroke& stroke, const PixelRect& clip) {
  // Pixel i of scanline j is at base + j·scan_step + i·pixel_step (floats; depth: one float a
  // pixel).
  const std::size_t width = static_cast<std::size_t>(fb.width());
  const std::size_t pixel_step = kTransposed ? 4 * width : 4,
                    scan_step = kTransposed ? 4 : 4 * width;
  const std::size_t zpixel_step = kTransposed ? width : 1, zscan_step = kTransposed ? 1 : width;
  float* const base = fb.data();
  float* const zbase = kDepth ? fb.depth_data() : nullptr;
  // Local copies: stores to the (float) pixels may not alias them, so they stay in registers.
  const PreparedStroke s = stroke;
  const CoverageProfile::Lookup profile = coverage_profile.lookup();
  const float reach = s.reach;
  // Rows whose centre j + ½ lies within the reach of the segment's y extent.
  const float y_lo = std::min(s.ay, s.ay + s.dy) - reach,
              y_hi = std::max(s.ay, s.ay + s.dy) + reach;
  const int row_lo = std::max(clip.y0, ceil_int(std::max(y_lo - 0.5f, clip.y0 - 1.0f)));
  const int row_hi = std::min(clip.y1 - 1, floor_int(std::min(y_hi - 0.5f, clip.y1 + 1.0f)));
  // Column bounds are clamped to this range before they become ints.
  const float x_min = clip.x0 - 1.0f, x_max = clip.x1 + 1.0f;
  const bool dot = s.inv_length2 == 0.0f;
  const float bx = s.ax + s.dx, by = s.ay + s.dy;
  const Float4 c0{s.c0.r, s.c0.g, s.c0.b, s.c0.a};
  const Float4 dc{s.dc.r, s.dc.g, s.dc.b, s.dc.a};
  const Float4 c1 = c0 + dc;
  const float z1 = s.z0 + s.dz;

  // A cap pixel i of row j: the nearest point is the end (ex, ey), colour c, depth z.
  auto cap = [&](float* row, float* zrow, int i, float cy, float ex, float ey, Float4 c, float z) {
    const float px = i + 0.5f - ex, py = cy - ey;
    const float coverage = profile.at_squared(px * px + py * py);
    blend(row + i * pixel_step, c, coverage);
    if constexpr (kDepth) {
      float& zp = zrow[i * zpixel_step];
      if (coverage > 0.0f && c[3] > 0.0f) zp = std::min(zp, z);
    }
  };

  if (dot) {
    const float reach2 = reach * reach;
    for (int j = row_lo; j <= row_hi; ++j) {
      const float cy = j + 0.5f, oy = cy - s.ay;
      const float half = std::sqrt(std::max(0.0f, reach2 - oy * oy));  // the disc's chord
      const int lo = std::max(clip.x0, ceil_int(std::clamp(s.ax - half - 0.5f, x_min, x_max)));
      const int hi = std::min(clip.x1 - 1, floor_int(std::clamp(s.ax + half - 0.5f, x_min, x_max)));
      float* row = base + j * scan_step;
      float* zrow = kDepth ? zbase + j * zscan_step : nullptr;
      for (int i = lo; i <= hi; ++i) cap(row, zrow, i, cy, s.ax, s.ay, c0, s.z0);
    }
    return;
  }

  const float length = 1.0f / std::sqrt(s.inv_length2);
  const float du = s.dx * s.inv_length2;  // u per pixel in x
  const float inv_du = du != 0.0f ? 1.0f / du : 0.0f;
  const float dd = s.dy / length;      // signed line distance per pixel in x
  const float cap_u = reach / length;  // the caps reach u = −R/L and 1 + R/L
  // Which end is on the left of a row: a when u grows with x.
  const bool a_left = du > 0.0f;
  const float lx = a_left ? s.ax : bx, ly = a_left ? s.ay : by, rx = a_left ? bx : s.ax,
              ry = a_left ? by : s.ay;
  const Float4 lc = a_left ? c0 : c1, rc = a_left ? c1 : c0;
  const float lz = a_left ? s.z0 : z1, rz = a_left ? z1 : s.z0;

  // Rows whose every pixel is interior take a short path: across the band at height y the
  // parameter is (y − a_y)/dy ± hb·|du|, so a row is all interior when (y − a_y)/dy lies in
  // [δ, 1 − δ], δ = hb·|du| (plus a hair for rounding).
  const float slope = s.dy != 0.0f ? s.dx / s.dy : 0.0f;  // x of the line per row
  const float inv_dy = s.dy != 0.0f ? 1.0f / s.dy : 0.0f;
  const float delta = s.band_half_width * std::abs(du) + 1e-4f;
  const float k_index =
      std::abs(dd) * profile.index_scale;  // table steps per pixel in x, across a row
  const float dd_index = dd * profile.index_scale;
  const Float4 c_step = dc * du;
  const Float4 ca_step = broadcast_alpha(c_step);
  const Float4 c0_alpha = broadcast_alpha(c0);

  for (int j = row_lo; j <= row_hi; ++j) {
    const float cy = j + 0.5f, oy = cy - s.ay;
    float* row = base + j * scan_step;
    float* zrow = kDepth ? zbase + j * zscan_step : nullptr;
    const float t_row = oy * inv_dy;
    if (s.dy != 0.0f && t_row >= delta && t_row <= 1.0f - delta) {
      const float x_c = s.ax + oy * slope;  // the line's x in this row
      const int lo =
          std::max(clip.x0, ceil_int(std::clamp(x_c - s.band_half_width - 0.5f, x_min, x_max)));
      const int hi = std::min(clip.x1 - 1,
                              floor_int(std::clamp(x_c + s.band_half_width - 0.5f, x_min, x_max)));
      const float offset = lo + 0.5f - x_c;
      // The distance to the line in table steps (signed; its magnitude indexes the table).
      float d = offset * k_index;
      float u = t_row + offset * du;
      Float4 c = c0 + dc * u;
      if constexpr (!kDepth) {
        interior_run<kGradient>(row + lo * pixel_step, pixel_step, hi - lo + 1, d, k_index, c,
                                c_step, profile);
      } else {
        Float4 ca = broadcast_alpha(c);
        float* pixel = row + lo * pixel_step;
        for (int i = lo; i <= hi; ++i, d += k_index, pixel += pixel_step) {
          const float coverage = profile.at_index_within_reach(std::abs(d));
          blend(pixel, kGradient ? c : c0, kGradient ? ca : c0_alpha, coverage);
          float& zp = zrow[i * zpixel_step];
          if (coverage > 0.0f && c[3] > 0.0f) zp = std::min(zp, s.z0 + u * s.dz);
          u += du;
          if constexpr (kGradient) c += c_step, ca += ca_step;
        }
      }
      continue;
    }

    const float uy = oy * s.dy * s.inv_length2;  // u at x = a_x; u(x) = uy + (x − a_x)·du
    // The span: the band ∩ the cap slab, as x of pixel centres.
    float x_lo = x_min, x_hi = x_max;
    if (s.dy != 0.0f) {
      const float x_line = s.ax + oy * slope;
      x_lo = std::max(x_lo, x_line - s.band_half_width);
      x_hi = std::min(x_hi, x_line + s.band_half_width);
    }
    // The interior, 0 ≤ u ≤ 1, as x of pixel centres.
    float in_x_lo, in_x_hi;
    if (du != 0.0f) {
      const float x_u0 = s.ax - uy * inv_du, x_u1 = s.ax + (1.0f - uy) * inv_du;
      const float x_ucap0 = s.ax + (-cap_u - uy) * inv_du,
                  x_ucap1 = s.ax + (1.0f + cap_u - uy) * inv_du;
      x_lo = std::max(x_lo, std::min(x_ucap0, x_ucap1));
      x_hi = std::min(x_hi, std::max(x_ucap0, x_ucap1));
      in_x_lo = std::min(x_u0, x_u1);
      in_x_hi = std::max(x_u0, x_u1);
    } else if (uy >= 0.0f && uy <= 1.0f) {
      in_x_lo = x_min, in_x_hi = x_max;  // vertical, and this row is beside the segment
    } else {
      in_x_lo = x_max, in_x_hi = x_min;  // vertical, and this row is beyond an end
    }
    const int lo = std::max(clip.x0, ceil_int(std::clamp(x_lo - 0.5f, x_min, x_max)));
    const int hi = std::min(clip.x1 - 1, floor_int(std::clamp(x_hi - 0.5f, x_min, x_max)));
    if (lo > hi) continue;
    int in_lo = std::max(lo, ceil_int(std::clamp(in_x_lo - 0.5f, x_min, x_max)));
    int in_hi = std::min(hi, floor_int(std::clamp(in_x_hi - 0.5f, x_min, x_max)));
    if (in_lo > in_hi) {
      // No interior pixel in this row: each is nearest to the end on its side of u = ½.
      for (int i = lo; i <= hi; ++i) {
        const bool near_a = uy + (i + 0.5f - s.ax) * du < 0.5f;
        cap(row, zrow, i, cy, near_a ? s.ax : bx, near_a ? s.ay : by, near_a ? c0 : c1,
            near_a ? s.z0 : z1);
      }
      continue;
    }
    for (int i = lo; i < in_lo; ++i) cap(row, zrow, i, cy, lx, ly, lc, lz);
    // Interior: d(x) = ((x − a_x)·dy − (y − a_y)·dx)/L, stepped by dd; colour and depth by du.
    float d = ((in_lo + 0.5f - s.ax) * s.dy - oy * s.dx) / length * profile.index_scale;
    float u = uy + (in_lo + 0.5f - s.ax) * du;
    Float4 c = c0 + dc * u;
    if constexpr (!kDepth) {
      interior_run<kGradient>(row + in_lo * pixel_step, pixel_step, in_hi - in_lo + 1, d, dd_index,
                              c, c_step, profile);
    } else {
      Float4 ca = broadcast_alpha(c);
      float* pixel = row + in_lo * pixel_step;
      for (int i = in_lo; i <= in_hi; ++i, d += dd_index, pixel += pixel_step) {
        const float coverage = profile.at_index_within_reach(std::abs(d));
        blend(pixel, kGradient ? c : c0, kGradient ? ca : c0_alpha, coverage);
        float& zp = zrow[i * zpixel_step];
        if (coverage > 0.0f && c[3] > 0.0f) zp = std::min(zp, s.z0 + u * s.dz);
        u += du;
        if constexpr (kGradient) c += c_step, ca += ca_step;
      }
    }
    for (int i = in_hi + 1; i <= hi; ++i) cap(row, zrow, i, cy, rx, ry, rc, rz);
  }
}

}  // namespace

std::optional<PreparedStroke> prepare_stroke(int width, int height, const CoverageProfile& profile,
                                             const StrokeEnd& a, const StrokeEnd& b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    return std::nullopt;
  // Clip to the picture grown by the reach: nothing outside it can touch a pixel centre.
  const double grow = profile.reach() + 1.0;
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (!clip_axis(a.x, dx, -grow, width + grow, t0, t1)) return std::nullopt;
  if (!clip_axis(a.y, dy, -grow, height + grow, t0, t1)) return std::nullopt;

  PreparedStroke s;
  s.reach = profile.reach();
  s.ax = static_cast<float>(a.x + t0 * dx);
  s.ay = static_cast<float>(a.y + t0 * dy);
  s.dx = static_cast<float>((t1 - t0) * dx);
  s.dy = static_cast<float>((t1 - t0) * dy);
  const float length2 = s.dx * s.dx + s.dy * s.dy;
  // A segment shorter than 1/1000 px is drawn as a dot: its parameter carries no information.
  s.inv_length2 = length2 > 1e-6f ? 1.0f / length2 : 0.0f;
  if (s.inv_length2 > 0.0f && s.dy != 0.0f)
    s.band_half_width = s.reach * std::sqrt(length2) / std::abs(s.dy);
  const float f0 = static_cast<float>(t0), f1 = static_cast<float>(t1);
  s.c0 = lerp(a.color, b.color, f0);
  const Rgba c1 = lerp(a.color, b.color, f1);
  s.dc = {c1.r - s.c0.r, c1.g - s.c0.g, c1.b - s.c0.b, c1.a - s.c0.a};
  s.z0 = a.depth + f0 * (b.depth - a.depth);
  s.dz = (f1 - f0) * (b.depth - a.depth);
  s.gradient = s.dc.r != 0 || s.dc.g != 0 || s.dc.b != 0 || s.dc.a != 0;
  return s;
}

namespace {
template <bool kTransposed>
void fill_oriented(Framebuffer& fb, const CoverageProfile& profile, const PreparedStroke& s,
                   const PixelRect& clip) {
  if (fb.has_depth()) {
    s.gradient ? fill_rows<true, true, kTransposed>(fb, profile, s, clip)
               : fill_rows<false, true, kTransposed>(fb, profile, s, clip);
  } else {
    s.gradient ? fill_rows<true, false, kTransposed>(fb, profile, s, clip)
               : fill_rows<false, false, kTransposed>(fb, profile, s, clip);
  }
}
}  // namespace

void fill_stroke(Framebuffer& fb, const CoverageProfile& profile, const PreparedStroke& s,
                 const PixelRect& clip) {
  if (std::abs(s.dy) <= std::abs(s.dx)) {
    fill_oriented<false>(fb, profile, s, clip);
    return;
  }
  // Steep: draw it by columns, as the shallow stroke it is with x and y swapped.
  PreparedStroke t = s;
  std::swap(t.ax, t.ay);
  std::swap(t.dx, t.dy);
  t.band_half_width = t.dy != 0.0f ? t.reach / (std::sqrt(t.inv_length2) * std::abs(t.dy)) : 0.0f;
  fill_oriented<true>(fb, profile, t, {clip.y0, clip.x0, clip.y1, clip.x1});
}

void draw_stroke(Framebuffer& fb, const CoverageProfile& profile, const StrokeEnd& a,
                 const StrokeEnd& b) {
  if (const auto s = prepare_stroke(fb.width(), fb.height(), profile, a, b)) {
    fill_stroke(fb, profile, *s, {0, 0, fb.width(), fb.height()});
  }
}

}  // namespace ndr
