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
// colours at f = 0 and f = 1.
//
// Faces are assumed convex, as the polytopes' faces and their perspective images are (a
// perspective step maps convex sets in front of the eye to convex sets). A non-convex face from a
// file is drawn as its convex hull's side lines allow: the intersection of its sides'
// half-planes, which for a non-convex polygon is smaller than the polygon.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "render/fragment_buffer.h"
#include "render/frame_geometry.h"
#include "render/framebuffer.h"
#include "render/framing.h"

namespace ndr {

struct FaceSide {
  float nx, ny, c;  // s(x, y) = nx·x + ny·y + c, |n| = 1, > 0 inside
};

struct PreparedFace {
  float x0 = 0, y0 = 0, x1 = 0,
        y1 = 0;  // where coverage can be > 0, in pixels (inside the picture)
  std::uint32_t first_side = 0, side_count = 0;  // into the frame's list of FaceSides
  float d0 = 0, ddx = 0, ddy = 0;                // depth plane
  float f0 = 0, fdx = 0, fdy = 0;                // depth-fraction plane (clamped per pixel)
  Rgba near_color, far_color;                    // premultiplied at f = 0 and f = 1
  float depth = 0;                               // the corners' mean depth
};

// The face `polygon` (pixels, with depths) prepared for drawing into a width × height picture,
// its sides appended to `sides`; nullopt when it covers no pixel (outside the picture, fewer than
// three corners, or no area).
std::optional<PreparedFace> prepare_face(std::span<const PixelPoint> polygon, int width, int height,
                                         const Framing& framing, const Rgba& near_color,
                                         const Rgba& far_color, std::vector<FaceSide>& sides);

// The face's fragments inside `clip` (within the buffer's band).
void fill_face(const PreparedFace& face, const FaceSide* sides, const PixelRect& clip,
               FragmentBuffer& out);

}  // namespace ndr
