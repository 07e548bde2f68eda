#pragma once
// Scanlines: the scanline walk of one stroke — its caps, its interior runs and its dot — shared by
// the rasteriser's kernels (line_rasterizer.cpp, raster_kernels.cpp, raster_kernels_avx2.cpp).
// The coverage model is coverage_profile.h's; the stroke's set-up is PreparedStroke's
// (line_rasterizer.h).
//
// A stroke is drawn into one of three targets (Target): composited "over" a framebuffer's pixels,
// as fragments for the A-buffer, or as factors 1 − α·coverage of a transmittance plane. How a
// transmittance run is computed is a policy (Runs): PortableRuns here, four pixels at a time in
// plain C++ (GCC vector extensions), or a kernel file's own for an instruction set.
//
// Internal to the kernel files: everything is in an unnamed namespace, so that each kernel file,
// compiled for its own instruction set, gets its own copies of these templates instead of one
// copy the linker would pick for all of them.

#include <ndrender/raster/coverage_profile.h>
#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/raster/line_rasterizer.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace ndr {
namespace {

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

// The table distance of pixel k of an interior run: d0 + k·dd, computed from k rather than
// stepped, so that no pixel waits for the one before it (a stepped float is a chain of additions,
// one pixel per addition's latency) and every path — composited, fragments, transmittance, scalar
// or four lanes — gives each pixel the same bits.
inline float run_distance(float d0, float dd, int k) { return d0 + static_cast<float>(k) * dd; }

// A run of interior pixels (no depth plane): pixel k = 0 … n−1 at p + k·step floats, with table
// distance |d0 + k·dd| (CoverageProfile::Lookup units) and colour c0 + k·c_step, each blended as
// dst + cov·(c − α·dst). (Four pixels at a time with SSE and 4×4 transposes measured slower: the
// transposes cost more than the scalar arithmetic they replace.)
template <bool kGradient>
inline void interior_run(float* p, std::size_t step, int n, float d0, float dd, Float4 c,
                         Float4 c_step, const CoverageProfile::Lookup& profile) {
  Float4 ca = broadcast_alpha(c);
  const Float4 ca_step = broadcast_alpha(c_step);
  for (int k = 0; k < n; ++k, p += step) {
    blend(p, c, ca, profile.at_index_within_reach(std::abs(run_distance(d0, dd, k))));
    if constexpr (kGradient) c += c_step, ca += ca_step;
  }
}

using Int4 = int __attribute__((vector_size(16)));

// The same run into a transmittance plane (one float per pixel, contiguous): each factor
// multiplied by 1 − α_k·coverage_k, α_k = α0 + k·α_step; four pixels at a time, the lanes'
// distances and alphas the scalar formula's bit for bit, only the four table reads scalar.
struct PortableRuns {
  template <bool kGradient>
  static void transmittance(float* t, int n, float d0, float dd, float alpha0, float alpha_step,
                            const CoverageProfile::Lookup& profile) {
    const auto alpha_at = [&](auto k) -> decltype(k) {
      if constexpr (kGradient) return alpha0 + k * alpha_step;
      return decltype(k){} + alpha0;  // loop-invariant
    };
    const Float4 lanes{0.0f, 1.0f, 2.0f, 3.0f};
    const Int4 magnitude = Int4{} + 0x7fffffff;
    int k = 0;
    for (; k + 4 <= n; k += 4) {
      const Float4 kf = static_cast<float>(k) + lanes;
      const Float4 d = d0 + kf * dd;
      const Int4 index = __builtin_convertvector((Float4)((Int4)d & magnitude), Int4);  // |d|
      const Float4 coverage{profile.table[index[0]], profile.table[index[1]],
                            profile.table[index[2]], profile.table[index[3]]};
      store4(t + k, load4(t + k) * (1.0f - alpha_at(kf) * coverage));
    }
    for (; k < n; ++k) {
      t[k] *= 1.0f - alpha_at(static_cast<float>(k)) *
                         profile.at_index_within_reach(std::abs(run_distance(d0, dd, k)));
    }
  }
};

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

// The helpers below are forced inline: fill_rows keeps every value of the stroke in registers
// (stores to the float pixels could alias anything reached through a pointer), which holds only
// while the helpers' state stays a local of fill_rows.
#define NDR_RASTER_INLINE [[gnu::always_inline]] inline

// Where a stroke's pixels go: composited "over" the framebuffer's pixels; as fragments to a
// FragmentBuffer (faces); or as factors 1 − α·coverage of a transmittance plane (strokes
// of one straight colour, stroke_transmittance.h).
enum class Target { kPixels, kFragments, kTransmittance };

// The framebuffer as the scanlines of one stroke: pixel i of scanline j is at
// base + j·scan_step + i·pixel_step floats (its depth at zbase + j·zscan_step + i·zpixel_step),
// and the clip is in the same coordinates. kTransposed: the scanlines are columns instead of rows,
// and the caller has swapped x and y of the stroke and the clip. kFragments: every pixel's colour
// × coverage and depth go to a FragmentBuffer instead of being composited. kTransmittance: `base`
// is a plane of one float per pixel of the clip only (no depth; pixel i of scanline j at
// base + (j − clip.y0)·width + i − clip.x0), multiplied by 1 − α·coverage.
template <bool kDepth, bool kTransposed, Target kTarget = Target::kPixels,
          class Runs = PortableRuns>
struct Scanlines {
  static constexpr bool kFragments = kTarget == Target::kFragments;
  static constexpr bool kTransmit = kTarget == Target::kTransmittance;
  static constexpr std::size_t kChannels = kTransmit ? 1 : 4;  // floats per pixel at base
  static_assert(!(kTransmit && (kDepth || kTransposed)));      // contiguous scanlines only

  Scanlines(std::size_t row_pixels, float* pixels, float* depth,
            const CoverageProfile& coverage_profile, const PixelRect& clip_rect,
            FragmentBuffer* fragment_buffer = nullptr, const std::uint64_t* opaque_masks = nullptr)
      : width(row_pixels),
        pixel_step(kTransposed ? kChannels * width : kChannels),
        scan_step(kTransposed ? kChannels : kChannels * width),
        zpixel_step(kTransposed ? width : 1),
        zscan_step(kTransposed ? 1 : width),
        base(pixels),
        zbase(kDepth ? depth : nullptr),
        profile(coverage_profile.lookup()),
        clip(clip_rect),
        x_min(clip_rect.x0 - 1.0f),
        x_max(clip_rect.x1 + 1.0f),
        fragments(fragment_buffer),
        opaque(opaque_masks) {}

  // kTransmit: whether pixels lo … hi of scanline j all lie in opaque blocks (OpaqueMasks, in
  // the clip's coordinates: one mask per kBlock scanlines, one bit per kBlock pixels).
  NDR_RASTER_INLINE bool opaque_span(int j, int lo, int hi) const {
    if constexpr (!kTransmit) return false;
    if (!opaque) return false;
    constexpr int kBlock = OpaqueMasks::kBlock;
    const std::uint64_t mask = opaque[(j - clip.y0) / kBlock];
    // A tile is at most 64 blocks wide.
    const std::uint64_t need = OpaqueMasks::bits((lo - clip.x0) / kBlock, (hi - clip.x0) / kBlock);
    return (mask & need) == need;
  }

  NDR_RASTER_INLINE float* row(int j) const {
    if constexpr (kFragments) scanline = j;
    return base + (kTransmit ? j - clip.y0 : j) * scan_step;
  }
  // Pixel i of the current scanline as a fragment.
  NDR_RASTER_INLINE void emit(int i, Float4 c, float coverage, float z) const {
    const Float4 src = c * coverage;
    if constexpr (kTransposed) {
      fragments->add(scanline, i, src[0], src[1], src[2], src[3], z);
    } else {
      fragments->add(i, scanline, src[0], src[1], src[2], src[3], z);
    }
  }
  NDR_RASTER_INLINE float* zrow(int j) const { return kDepth ? zbase + j * zscan_step : nullptr; }
  // The first (last) pixel of a scanline whose centre i + ½ is at or after (before) x, within the
  // clip. x is clamped to just outside the clip first, so that it fits an int.
  NDR_RASTER_INLINE int first(float x) const {
    return std::max(clip.x0, ceil_int(std::clamp(x - 0.5f, x_min, x_max)));
  }
  NDR_RASTER_INLINE int last(float x) const {
    return std::min(clip.x1 - 1, floor_int(std::clamp(x - 0.5f, x_min, x_max)));
  }
  // Scanlines j whose centre j + ½ lies in [y_lo, y_hi], within the clip.
  NDR_RASTER_INLINE int first_scanline(float y_lo) const {
    return std::max(clip.y0, ceil_int(std::max(y_lo - 0.5f, clip.y0 - 1.0f)));
  }
  NDR_RASTER_INLINE int last_scanline(float y_hi) const {
    return std::min(clip.y1 - 1, floor_int(std::min(y_hi - 0.5f, clip.y1 + 1.0f)));
  }

  // A cap pixel i of scanline j (centre ordinate cy): the nearest point of the stroke is the end
  // (ex, ey), with colour c and depth z.
  NDR_RASTER_INLINE void cap(float* row, float* zrow, int i, float cy, float ex, float ey, Float4 c,
                             float z) const {
    const float px = i + 0.5f - ex, py = cy - ey;
    const float coverage = profile.at_squared(px * px + py * py);
    if constexpr (kFragments) {
      emit(i, c, coverage, z);
      return;
    }
    if constexpr (kTransmit) {
      row[i - clip.x0] *= 1.0f - c[3] * coverage;
      return;
    }
    blend(row + i * pixel_step, c, coverage);
    if constexpr (kDepth) {
      float& zp = zrow[i * zpixel_step];
      if (coverage > 0.0f && c[3] > 0.0f) zp = std::min(zp, z);
    }
  }

  // The interior pixels lo … hi of a scanline, where the nearest point is inside the segment: the
  // table distance d (signed) steps by dd, the parameter u by du, the colour c by c_step, and the
  // depth is z0 + u·dz; c0 is the colour of a stroke without a gradient.
  template <bool kGradient>
  NDR_RASTER_INLINE void interior(float* row, float* zrow, int lo, int hi, float d, float dd,
                                  float u, float du, Float4 c, Float4 c_step, Float4 c0, float z0,
                                  float dz) const {
    if constexpr (kFragments) {
      for (int i = lo; i <= hi; ++i) {
        emit(i, kGradient ? c : c0,
             profile.at_index_within_reach(std::abs(run_distance(d, dd, i - lo))), z0 + u * dz);
        u += du;
        if constexpr (kGradient) c += c_step;
      }
    } else if constexpr (kTransmit) {
      Runs::template transmittance<kGradient>(row + (lo - clip.x0), hi - lo + 1, d, dd,
                                              kGradient ? c[3] : c0[3], c_step[3], profile);
    } else if constexpr (!kDepth) {
      interior_run<kGradient>(row + lo * pixel_step, pixel_step, hi - lo + 1, d, dd, c, c_step,
                              profile);
    } else {
      Float4 ca = broadcast_alpha(c);
      const Float4 ca_step = broadcast_alpha(c_step);
      const Float4 c0_alpha = broadcast_alpha(c0);
      float* pixel = row + lo * pixel_step;
      for (int i = lo; i <= hi; ++i, pixel += pixel_step) {
        const float coverage = profile.at_index_within_reach(std::abs(run_distance(d, dd, i - lo)));
        blend(pixel, kGradient ? c : c0, kGradient ? ca : c0_alpha, coverage);
        float& zp = zrow[i * zpixel_step];
        if (coverage > 0.0f && c[3] > 0.0f) zp = std::min(zp, z0 + u * dz);
        u += du;
        if constexpr (kGradient) c += c_step, ca += ca_step;
      }
    }
  }

  const std::size_t width;
  const std::size_t pixel_step, scan_step, zpixel_step, zscan_step;
  float* const base;
  float* const zbase;
  const CoverageProfile::Lookup profile;
  const PixelRect clip;
  const float x_min, x_max;  // column bounds are clamped to this range before they become ints
  FragmentBuffer* const fragments;
  const std::uint64_t* const opaque;  // kTransmit: OpaqueMasks for this orientation, or null
  mutable int scanline = 0;           // kFragments: the scanline row() was last asked for
};

// A dot (a == b): each scanline crosses the disc of the reach in one chord, all cap pixels.
template <bool kDepth, bool kTransposed, Target kTarget, class Runs>
NDR_RASTER_INLINE void fill_dot(const Scanlines<kDepth, kTransposed, kTarget, Runs>& lines,
                                const PreparedStroke& s) {
  const float reach = s.reach, reach2 = reach * reach;
  const Float4 c0{s.c0.r, s.c0.g, s.c0.b, s.c0.a};
  // (A segment shorter than 1/1000 px is a dot too: its extent still bounds the scanlines.)
  const int row_lo = lines.first_scanline(std::min(s.ay, s.ay + s.dy) - reach);
  const int row_hi = lines.last_scanline(std::max(s.ay, s.ay + s.dy) + reach);
  for (int j = row_lo; j <= row_hi; ++j) {
    const float cy = j + 0.5f, oy = cy - s.ay;
    const float half = std::sqrt(std::max(0.0f, reach2 - oy * oy));  // the disc's chord
    const int lo = lines.first(s.ax - half), hi = lines.last(s.ax + half);
    float* row = lines.row(j);
    float* zrow = lines.zrow(j);
    for (int i = lo; i <= hi; ++i) lines.cap(row, zrow, i, cy, s.ax, s.ay, c0, s.z0);
  }
}

// A segment, scanline by scanline. Each scanline is cut where the nearest point of the segment
// changes kind: where it is an end (the caps: distance to that end, one square root), and where it
// is inside the segment (the interior: distance to the line, linear in x — stepped by a constant,
// as are the colour and the depth). With u(x) the parameter of the nearest point of the whole
// line, the interior is 0 ≤ u ≤ 1, and the capsule lies inside the band |distance to the line| ≤ R
// and the slab −R/L ≤ u ≤ 1 + R/L; all four bounds are straight lines, so each scanline's span is
// a few multiply-adds. Rounding may put a pixel at u ≈ 0 on either side of a cut: both sides give
// the same distance there.
template <bool kGradient, bool kDepth, bool kTransposed, Target kTarget, class Runs>
struct SegmentRows {
  NDR_RASTER_INLINE SegmentRows(const Scanlines<kDepth, kTransposed, kTarget, Runs>& scanlines,
                                const PreparedStroke& stroke)
      : lines(scanlines),
        s(stroke),
        bx(s.ax + s.dx),
        by(s.ay + s.dy),
        c0{s.c0.r, s.c0.g, s.c0.b, s.c0.a},
        dc{s.dc.r, s.dc.g, s.dc.b, s.dc.a},
        c1(c0 + dc),
        z1(s.z0 + s.dz),
        length(1.0f / std::sqrt(s.inv_length2)),
        du(s.dx * s.inv_length2),
        inv_du(du != 0.0f ? 1.0f / du : 0.0f),
        dd(s.dy / length),
        cap_u(s.reach / length),
        a_left(du > 0.0f),
        lx(a_left ? s.ax : bx),
        ly(a_left ? s.ay : by),
        rx(a_left ? bx : s.ax),
        ry(a_left ? by : s.ay),
        lc(a_left ? c0 : c1),
        rc(a_left ? c1 : c0),
        lz(a_left ? s.z0 : z1),
        rz(a_left ? z1 : s.z0),
        slope(s.dy != 0.0f ? s.dx / s.dy : 0.0f),
        inv_dy(s.dy != 0.0f ? 1.0f / s.dy : 0.0f),
        delta(s.band_half_width * std::abs(du) + 1e-4f),
        k_index(std::abs(dd) * scanlines.profile.index_scale),
        dd_index(dd * scanlines.profile.index_scale),
        c_step(dc * du) {}

  // Scanlines whose centre j + ½ lies within the reach of the segment's y extent.
  NDR_RASTER_INLINE void fill() const {
    const float y_lo = std::min(s.ay, by) - s.reach, y_hi = std::max(s.ay, by) + s.reach;
    const int row_hi = lines.last_scanline(y_hi);
    for (int j = lines.first_scanline(y_lo); j <= row_hi; ++j) {
      const float oy = j + 0.5f - s.ay;
      const float t_row = oy * inv_dy;
      if (s.dy != 0.0f && t_row >= delta && t_row <= 1.0f - delta) {
        interior_row(j, oy, t_row);
      } else {
        mixed_row(j, oy);
      }
    }
  }

  // A scanline whose every pixel is interior: across the band at height y the parameter is
  // (y − a_y)/dy ± hb·|du|, so a scanline is all interior when (y − a_y)/dy lies in [δ, 1 − δ],
  // δ = hb·|du| (plus a hair for rounding).
  NDR_RASTER_INLINE void interior_row(int j, float oy, float t_row) const {
    const float x_c = s.ax + oy * slope;  // the line's x in this scanline
    const int lo = lines.first(x_c - s.band_half_width);
    const int hi = lines.last(x_c + s.band_half_width);
    if (lo > hi || lines.opaque_span(j, lo, hi)) return;
    const float offset = lo + 0.5f - x_c;
    // The distance to the line in table steps (signed; its magnitude indexes the table).
    const float d = offset * k_index;
    const float u = t_row + offset * du;
    lines.template interior<kGradient>(lines.row(j), lines.zrow(j), lo, hi, d, k_index, u, du,
                                       c0 + dc * u, c_step, c0, s.z0, s.dz);
  }

  // A scanline that meets a cap: cap pixels left of the interior, the interior, cap pixels right
  // of it (or, with no interior pixel, each pixel nearest to the end on its side of u = ½).
  NDR_RASTER_INLINE void mixed_row(int j, float oy) const {
    const float cy = j + 0.5f;
    float* row = lines.row(j);
    float* zrow = lines.zrow(j);
    const float uy = oy * s.dy * s.inv_length2;  // u at x = a_x; u(x) = uy + (x − a_x)·du
    // The span: the band ∩ the cap slab, as x of pixel centres.
    float x_lo = lines.x_min, x_hi = lines.x_max;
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
      in_x_lo = lines.x_min, in_x_hi = lines.x_max;  // vertical, and beside the segment
    } else {
      in_x_lo = lines.x_max, in_x_hi = lines.x_min;  // vertical, and beyond an end
    }
    const int lo = lines.first(x_lo), hi = lines.last(x_hi);
    if (lo > hi || lines.opaque_span(j, lo, hi)) return;
    const int in_lo = std::max(lo, lines.first(in_x_lo));
    const int in_hi = std::min(hi, lines.last(in_x_hi));
    if (in_lo > in_hi) {
      for (int i = lo; i <= hi; ++i) {
        const bool near_a = uy + (i + 0.5f - s.ax) * du < 0.5f;
        lines.cap(row, zrow, i, cy, near_a ? s.ax : bx, near_a ? s.ay : by, near_a ? c0 : c1,
                  near_a ? s.z0 : z1);
      }
      return;
    }
    for (int i = lo; i < in_lo; ++i) lines.cap(row, zrow, i, cy, lx, ly, lc, lz);
    // Interior: d(x) = ((x − a_x)·dy − (y − a_y)·dx)/L, stepped by dd; colour and depth by du.
    const float d = ((in_lo + 0.5f - s.ax) * s.dy - oy * s.dx) / length * lines.profile.index_scale;
    const float u = uy + (in_lo + 0.5f - s.ax) * du;
    lines.template interior<kGradient>(row, zrow, in_lo, in_hi, d, dd_index, u, du, c0 + dc * u,
                                       c_step, c0, s.z0, s.dz);
    for (int i = in_hi + 1; i <= hi; ++i) lines.cap(row, zrow, i, cy, rx, ry, rc, rz);
  }

  const Scanlines<kDepth, kTransposed, kTarget, Runs>& lines;
  // Local copies: stores to the (float) pixels may not alias them, so they stay in registers.
  const PreparedStroke s;
  const float bx, by;
  const Float4 c0, dc, c1;  // the colours at a and b, and their difference
  const float z1;
  const float length;
  const float du;  // u per pixel in x
  const float inv_du;
  const float dd;     // signed line distance per pixel in x
  const float cap_u;  // the caps reach u = −R/L and 1 + R/L
  const bool a_left;  // which end is on the left of a scanline: a when u grows with x
  const float lx, ly, rx, ry;
  const Float4 lc, rc;
  const float lz, rz;
  const float slope;  // x of the line per scanline
  const float inv_dy;
  const float delta;
  const float k_index;   // table steps per pixel in x, across an all-interior scanline
  const float dd_index;  // the same, signed
  const Float4 c_step;
};

// kTransposed: steep strokes are drawn by columns, so that every scanline holds at least
// 2R/√2 pixels and the per-scanline set-up is shared by as many pixels as possible.
template <bool kGradient, bool kDepth, bool kTransposed, Target kTarget = Target::kPixels,
          class Runs = PortableRuns>
void fill_rows(std::size_t width, float* pixels, float* depth,
               const CoverageProfile& coverage_profile, const PreparedStroke& stroke,
               const PixelRect& clip, FragmentBuffer* fragments = nullptr,
               const std::uint64_t* opaque = nullptr) {
  const Scanlines<kDepth, kTransposed, kTarget, Runs> lines(width, pixels, depth, coverage_profile,
                                                            clip, fragments, opaque);
  const PreparedStroke s = stroke;
  if (s.inv_length2 == 0.0f) {
    fill_dot(lines, s);
  } else {
    SegmentRows<kGradient, kDepth, kTransposed, kTarget, Runs>(lines, s).fill();
  }
}

template <bool kGradient, bool kDepth, bool kTransposed>
void fill_rows(Framebuffer& fb, const CoverageProfile& coverage_profile,
               const PreparedStroke& stroke, const PixelRect& clip) {
  fill_rows<kGradient, kDepth, kTransposed>(static_cast<std::size_t>(fb.width()), fb.data(),
                                            fb.depth_data(), coverage_profile, stroke, clip);
}

// A steep stroke as the shallow one it is with x and y swapped (drawn by columns).
inline PreparedStroke transposed(const PreparedStroke& s) {
  PreparedStroke t = s;
  std::swap(t.ax, t.ay);
  std::swap(t.dx, t.dy);
  t.band_half_width = t.dy != 0.0f ? t.reach / (std::sqrt(t.inv_length2) * std::abs(t.dy)) : 0.0f;
  return t;
}

inline PixelRect transposed(const PixelRect& r) { return {r.y0, r.x0, r.y1, r.x1}; }

#undef NDR_RASTER_INLINE

}  // namespace
}  // namespace ndr
