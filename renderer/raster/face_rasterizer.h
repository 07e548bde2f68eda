#pragma once
// Anti-aliased convex polygons (the projected faces) as fragments for the A-buffer
// (fragment_buffer.h).
//
// A face is the intersection of the half-planes of its sides: side i has the unit inward normal
// n_i and the signed distance s_i(q) = n_i·q + c_i of a pixel centre q (> 0 inside). The
// coverage of a pixel is
//   coverage(q) = Π_i clamp(s_i(q) + ½, 0, 1),
// which is the exact area of a pixel cut by one side (for a side not steeper than the pixel's
// diagonal it is the box filter to first order), 1 inside, and falls off smoothly at corners.
// Each scanline's span is where every factor is > 0: one bound per side, so a face costs its
// area plus a few operations a scanline.
//
// Depth is the least-squares plane d(x, y) = d₀ + d_x·x + d_y·y through the corners' depths (exact
// for triangles; the projected depth of a square is close to planar), and colour is depth-cued
// per pixel: the depth fraction f (Framing::depth_fraction, clamped to [0, 1]) is affine in the
// depth, and depth_cued_color is affine in f, so the colour is near + f·(far − near) of the face's
// colours at f = 0 and f = 1. A lit face (face_lighting.h) multiplies its colour, not its alpha,
// by its shade: one number, or the least-squares plane through its corners' shades, clamped to
// [0, 1] per pixel. An unlit face has the shade 1, which leaves every product as it was, bit for
// bit.
//
// Faces are assumed convex, as the polytopes' faces and their perspective images are (a
// perspective step maps convex sets in front of the eye to convex sets). A non-convex face from a
// file is drawn as its convex hull's side lines allow: the intersection of its sides'
// half-planes, which for a non-convex polygon is smaller than the polygon.

#include <ndrender/projection/frame_geometry.h>
#include <ndrender/projection/framing.h>
#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/framebuffer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace ndr {

struct FaceSide {
  float nx, ny, c;  // s(x, y) = nx·x + ny·y + c, |n| = 1, > 0 inside
  float inv_nx;     // 1/nx (0 for a horizontal side), for the span bounds
};

struct PreparedFace {
  float x0 = 0, y0 = 0, x1 = 0,
        y1 = 0;  // where coverage can be > 0, in pixels (inside the picture)
  std::uint32_t first_side = 0, side_count = 0;  // into the frame's list of FaceSides
  float d0 = 0, ddx = 0, ddy = 0;                // depth plane
  float f0 = 0, fdx = 0, fdy = 0;                // depth-fraction plane (clamped per pixel)
  Rgba near_color, far_color;                    // premultiplied at f = 0 and f = 1
  float depth = 0;                               // the corners' mean depth
  float s0 = 1, sdx = 0, sdy = 0;                // shade plane (1: unlit)
};

// The face `polygon` (pixels, with depths) prepared for drawing into a width × height picture,
// its sides appended to `sides`; nullopt when it covers no pixel (outside the picture, fewer than
// three corners, or no area). `shades`: none (unlit), one (flat), or one per corner of `polygon`.
std::optional<PreparedFace> prepare_face(std::span<const PixelPoint> polygon, int width, int height,
                                         const Framing& framing, const Rgba& near_color,
                                         const Rgba& far_color, std::vector<FaceSide>& sides,
                                         std::span<const float> shades = {});

// The face's shade at the pixel centre (cx, cy).
inline float face_shade(const PreparedFace& f, float cx, float cy) {
  return std::min(std::max(f.s0 + f.sdx * cx + f.sdy * cy, 0.0f), 1.0f);
}

// The face's premultiplied colour × `coverage` at the pixel centre (cx, cy), and its depth there:
// the one definition of a face's fragment, shared by the A-buffer (fill_face) and its one-colour
// fast path (face_transmittance.h), so that both see bit for bit the same α.
struct FaceSample {
  float r, g, b, a, depth;
};
inline FaceSample face_sample(const PreparedFace& f, float cx, float cy, float coverage) {
  const Rgba& cn = f.near_color;
  const Rgba& cf = f.far_color;
  const float t = std::min(std::max(f.f0 + f.fdx * cx + f.fdy * cy, 0.0f), 1.0f);
  const float shade = face_shade(f, cx, cy);
  return {(cn.r + t * (cf.r - cn.r)) * coverage * shade,
          (cn.g + t * (cf.g - cn.g)) * coverage * shade,
          (cn.b + t * (cf.b - cn.b)) * coverage * shade, (cn.a + t * (cf.a - cn.a)) * coverage,
          f.d0 + f.ddx * cx + f.ddy * cy};
}

// The pixels of `clip` the face may cover, scanline by scanline, left to right:
//   edge(i, j, coverage) for a pixel near a side (coverage computed, possibly 0),
//   run(j, lo, hi) for the pixels lo..hi of row j inside every side by ½ px (coverage exactly 1).
// Each pixel is visited once. fill_face and FaceTransmittance::fill_face both scan with this.
// scan_face_rows takes row_clip(j, x0, x1) as well, which may narrow the columns [x0, x1) of row j
// (inside the clip) or return false to skip the row: the pixels it keeps are visited as scan_face
// visits them, with the same coverage (a pixel's coverage and whether it lies in a run depend on
// the face's sides only).
template <class RowClip, class Edge, class Run>
void scan_face_rows(const PreparedFace& f, const FaceSide* sides, const PixelRect& clip,
                    RowClip&& row_clip, Edge&& edge, Run&& run) {
  const int row_lo = std::max(clip.y0, static_cast<int>(std::ceil(f.y0 - 0.5f)));
  const int row_hi = std::min(clip.y1 - 1, static_cast<int>(std::floor(f.y1 - 0.5f)));
  const FaceSide* side = sides + f.first_side;
  const std::uint32_t n = f.side_count;
  // Per scanline, each side's s + ½ = nx·x + rest (the polytopes' faces have up to 6 sides after
  // clipping; a longer polygon from a file takes the heap).
  float rest_local[16];
  std::vector<float> rest_heap;
  float* rest = rest_local;
  if (n > 16) rest_heap.resize(n), rest = rest_heap.data();
  for (int j = row_lo; j <= row_hi; ++j) {
    int clip_x0 = clip.x0, clip_x1 = clip.x1;
    if (!row_clip(j, clip_x0, clip_x1)) continue;
    const float cy = j + 0.5f;
    // The pixel centres x where every side's factor is > 0 (s_i > −½), within the clip, and the
    // interior, where every s_i ≥ ½ (coverage 1).
    // The bounding box is widened by a pixel: the product of the sides' factors is > 0 up to
    // about a pixel beyond an acute corner (the coverage "falls off smoothly at corners"), and
    // those pixels are drawn as they always were.
    float in_lo = std::max(f.x0, clip_x0 + 0.5f);
    float in_hi = std::min(f.x1, clip_x1 - 0.5f);
    float x_lo = std::max(f.x0 - 1.0f, clip_x0 + 0.5f);
    float x_hi = std::min(f.x1 + 1.0f, clip_x1 - 0.5f);
    for (std::uint32_t k = 0; k < n; ++k) {
      const FaceSide& s = side[k];
      const float r = s.ny * cy + s.c + 0.5f;
      rest[k] = r;
      if (s.nx > 1e-6f) {
        x_lo = std::max(x_lo, -r * s.inv_nx);
        in_lo = std::max(in_lo, (1.0f - r) * s.inv_nx);  // s − ½ = nx·x + r − 1
      } else if (s.nx < -1e-6f) {
        x_hi = std::min(x_hi, -r * s.inv_nx);
        in_hi = std::min(in_hi, (1.0f - r) * s.inv_nx);
      } else {
        if (r <= 0.0f) x_hi = x_lo - 1;  // a horizontal side with this scanline outside it
        if (r < 1.0f) in_hi = in_lo - 1;
      }
    }
    if (!(x_lo <= x_hi)) continue;
    // Pixels i with centre i + ½ in [x_lo, x_hi], of which those in [in_lo, in_hi] have
    // coverage 1. The bounds are as exact as s itself is in float (its rounding, about
    // 10⁻⁴ px with corners 2 000 px from the origin, is also the error of the coverage formula):
    // a pixel just outside a bound would get a coverage within that of 0 (or of 1).
    const int lo = std::max(clip_x0, static_cast<int>(std::ceil(x_lo - 0.5f)));
    const int hi = std::min(clip_x1 - 1, static_cast<int>(std::floor(x_hi - 0.5f)));
    if (lo > hi) continue;
    int inner_lo = hi + 1, inner_hi = hi;  // empty
    if (in_lo <= in_hi) {
      inner_lo = std::max(lo, static_cast<int>(std::ceil(in_lo - 0.5f)));
      inner_hi = std::min(hi, static_cast<int>(std::floor(in_hi - 0.5f)));
      if (inner_lo > inner_hi) inner_lo = hi + 1, inner_hi = hi;
    }
    const auto covered = [&](int i) {
      const float cx = i + 0.5f;
      float coverage = 1.0f;
      for (std::uint32_t k = 0; k < n; ++k)
        coverage *= std::min(std::max(side[k].nx * cx + rest[k], 0.0f), 1.0f);
      edge(i, j, coverage);
    };
    for (int i = lo; i < inner_lo; ++i) covered(i);
    if (inner_lo <= inner_hi) run(j, inner_lo, inner_hi);
    for (int i = std::max(lo, inner_hi + 1); i <= hi; ++i) covered(i);
  }
}

template <class Edge, class Run>
void scan_face(const PreparedFace& f, const FaceSide* sides, const PixelRect& clip, Edge&& edge,
               Run&& run) {
  scan_face_rows(
      f, sides, clip, [](int, int&, int&) { return true; }, edge, run);
}

// The face's fragments inside `clip` (within the buffer's band).
void fill_face(const PreparedFace& face, const FaceSide* sides, const PixelRect& clip,
               FragmentBuffer& out);

}  // namespace ndr
