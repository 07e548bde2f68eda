#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/raster/raster_kernels.h>
#include <ndrender/raster/scanlines.h>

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

// Marks dirty (framebuffer.h) every pixel of `clip` that the stroke may write. Every pixel the
// scanlines change has its centre within the reach R of the segment (coverage is 0 at and
// beyond it, and a pixel blended with coverage 0 keeps its bits), so inside the segment's
// extent grown by R and, across a band of rows y0 … y1, inside the band |distance to the line|
// ≤ R: x(y) ± R·L/|dy| with x(y) = a_x + (y − a_y)·dx/dy (PreparedStroke::band_half_width), taken
// at the rows' centres. That is a superset of PreparedStroke::slab_x_range, with no division per
// band. The float rounding of the scanlines' own bounds is covered twice over: R is taken ½ px
// larger here, and one more pixel each side and one more row above and below are marked.
void mark_stroke(Framebuffer& fb, const PreparedStroke& s, const PixelRect& clip) {
  const float reach = s.reach + 0.5f;
  const float bx = s.ax + s.dx, by = s.ay + s.dy;
  const float x_lo = std::min(s.ax, bx) - reach, x_hi = std::max(s.ax, bx) + reach;
  const float y_lo = std::min(s.ay, by) - reach, y_hi = std::max(s.ay, by) + reach;
  // Pixel columns and rows whose centres lie in [lo, hi], one more each side, within the clip.
  const auto first = [](float v, int lo, int hi) {
    return std::max(lo, floor_int(std::clamp(v - 0.5f, lo - 2.0f, hi + 2.0f)));
  };
  const auto last = [](float v, int lo, int hi) {
    return std::min(hi - 1, ceil_int(std::clamp(v - 0.5f, lo - 2.0f, hi + 2.0f)));
  };
  const int col_lo = first(x_lo, clip.x0, clip.x1), col_hi = last(x_hi, clip.x0, clip.x1);
  const int row_lo = first(y_lo, clip.y0, clip.y1), row_hi = last(y_hi, clip.y0, clip.y1);
  if (col_lo > col_hi || row_lo > row_hi) return;
  const bool banded = s.inv_length2 > 0.0f && s.dy != 0.0f;
  if (!banded) {  // a dot, or horizontal: the extent is all there is
    fb.mark_dirty(col_lo, row_lo, col_hi + 1, row_hi + 1);
    return;
  }
  const float slope = s.dx / s.dy;
  const float half_width = reach / (std::sqrt(s.inv_length2) * std::abs(s.dy));
  constexpr int kRows = Framebuffer::kDirtyRows;
  for (int y0 = row_lo; y0 <= row_hi;) {
    const int y1 = std::min(row_hi, (y0 / kRows + 1) * kRows - 1);  // the band's last row
    const float xa = s.ax + (y0 + 0.5f - s.ay) * slope, xb = s.ax + (y1 + 0.5f - s.ay) * slope;
    const int lo = std::max(col_lo, first(std::min(xa, xb) - half_width, clip.x0, clip.x1));
    const int hi = std::min(col_hi, last(std::max(xa, xb) + half_width, clip.x0, clip.x1));
    if (lo <= hi) fb.mark_dirty(lo, y0, hi + 1, y1 + 1);
    y0 = y1 + 1;
  }
}
}  // namespace

void fill_stroke(Framebuffer& fb, const CoverageProfile& profile, const PreparedStroke& s,
                 const PixelRect& clip, bool clip_marked) {
  if (!clip_marked) mark_stroke(fb, s, clip);
  if (std::abs(s.dy) <= std::abs(s.dx)) {
    fill_oriented<false>(fb, profile, s, clip);
    return;
  }
  // Steep: draw it by columns, as the shallow stroke it is with x and y swapped.
  fill_oriented<true>(fb, profile, transposed(s), transposed(clip));
}

namespace {
// fill_rows into the fragments of a FragmentBuffer, in both orientations.
void fill_fragments(std::size_t width, float* pixels, const CoverageProfile& profile,
                    const PreparedStroke& s, const PixelRect& clip, FragmentBuffer* out) {
  constexpr Target kTarget = Target::kFragments;
  if (std::abs(s.dy) <= std::abs(s.dx)) {
    s.gradient
        ? fill_rows<true, false, false, kTarget>(width, pixels, nullptr, profile, s, clip, out)
        : fill_rows<false, false, false, kTarget>(width, pixels, nullptr, profile, s, clip, out);
    return;
  }
  const PreparedStroke t = transposed(s);
  t.gradient ? fill_rows<true, false, true, kTarget>(width, pixels, nullptr, profile, t,
                                                     transposed(clip), out)
             : fill_rows<false, false, true, kTarget>(width, pixels, nullptr, profile, t,
                                                      transposed(clip), out);
}

}  // namespace

void collect_stroke(Framebuffer& fb, const CoverageProfile& profile, const PreparedStroke& s,
                    const PixelRect& clip, FragmentBuffer& out) {
  fill_fragments(static_cast<std::size_t>(fb.width()), fb.data(), profile, s, clip, &out);
}

void fill_stroke_transmittance(const TransmittancePlanes& planes, const CoverageProfile& profile,
                               const PreparedStroke& s, const OpaqueMasks& opaque,
                               const RasterKernels& kernels) {
  if (std::abs(s.dy) <= std::abs(s.dx)) {
    kernels.fill_factor(planes.rows, profile, s, planes.tile, opaque.rows);
  } else {  // steep: by columns, the rows of the transposed factor
    kernels.fill_factor(planes.columns, profile, transposed(s), transposed(planes.tile),
                        opaque.columns);
  }
}

void fill_stroke_transmittance(const TransmittancePlanes& planes, const CoverageProfile& profile,
                               const PreparedStroke& s, const OpaqueMasks& opaque) {
  fill_stroke_transmittance(planes, profile, s, opaque, raster_kernels());
}

void draw_stroke(Framebuffer& fb, const CoverageProfile& profile, const StrokeEnd& a,
                 const StrokeEnd& b) {
  if (const auto s = prepare_stroke(fb.width(), fb.height(), profile, a, b)) {
    fill_stroke(fb, profile, *s, {0, 0, fb.width(), fb.height()});
  }
}

}  // namespace ndr
