#pragma once
// Depth cueing: the coordinates the projection removed (their sum, ProjectionChain's depth,
// mapped by Framing to a fraction f ∈ [0, 1] over the whole animation, 0 = nearest) change a
// stroke's colour, so the hidden axes stay readable in the picture:
//
//   kNone: C = c·α
//   kFade: C = c·α·(1 − k·f), with alpha scaled alike: far strokes fade into the background,
//          whatever its colour (premultiplied "over" makes this a fade, not a darkening)
//   kHue:  C = ((1 − k·f)·c + k·f·c_depth)·α: far strokes shift toward the style's depth colour
//
// with α the object's opacity and k its depth_cue_strength. All in linear light, premultiplied.

#include <ndrender/raster/framebuffer.h>
#include <ndrender/scene/scene.h>

namespace ndr {

Rgba depth_cued_color(const LinearRgb& base, const ObjectStyle& style, float depth_fraction);

// A plain premultiplied colour: c·α.
inline Rgba premultiplied(const LinearRgb& c, float alpha) {
  return {c.r * alpha, c.g * alpha, c.b * alpha, alpha};
}

}  // namespace ndr
