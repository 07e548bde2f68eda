#pragma once
// draw_stroke: one anti-aliased stroke into a Framebuffer — the capsule of all points within the
// profile's reach of the segment a–b (round caps; a == b draws a round dot).
//
// For each pixel centre q near the segment: t = clamp((q − a)·(b − a) / |b − a|², 0, 1) is the
// nearest point's parameter, d² = |q − (a + t(b − a))|² its squared distance, the coverage is
// CoverageProfile::at_squared(d²), the colour and depth are interpolated at t, and the
// premultiplied colour × coverage is composited "over" the pixel (framebuffer.h).
//
// Rows are visited only where the capsule is, and in each row only the columns of the segment's
// slab [y − reach, y + reach], so a long diagonal costs its length, not its bounding box.
// Coordinates are pixels (pixel (i, j) is centred at (i + ½, j + ½)); they may be anywhere — even
// far outside the picture after near-plane clipping — the segment is first clipped (in double
// precision) to the picture grown by the reach. Non-finite ends draw nothing.

#include "render/coverage_profile.h"
#include "render/framebuffer.h"

namespace ndr {

struct StrokeEnd {
  double x = 0, y = 0;  // pixels
  Rgba color;           // premultiplied, linear
  float depth = 0;      // for the depth plane, if the framebuffer has one
};

void draw_stroke(Framebuffer& framebuffer, const CoverageProfile& profile, const StrokeEnd& a, const StrokeEnd& b);

inline void draw_dot(Framebuffer& framebuffer, const CoverageProfile& profile, const StrokeEnd& centre) {
  draw_stroke(framebuffer, profile, centre, centre);
}

}  // namespace ndr
