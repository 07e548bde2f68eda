#pragma once
// StrokeTone: the curve that maps a thin stroke's filtered coverage c (coverage_profile.h) to the
// coverage g(c) that, composited "over" in linear light, gives the pixel an SVG or PDF viewer
// shows for it: viewers (librsvg, poppler, browsers: cairo's image surfaces) blend a stroke's
// anti-aliased border in sRGB-encoded values, and line art looks right that way.
//
// Over a background of luminance Y_b, a stroke whose colour (composited over the background at
// the object's typical alpha, as the vector writer writes it) has luminance Y_s, a viewer shows
//   E(c) = c·enc(Y_s) + (1 − c)·enc(Y_b)              (enc, dec: core/srgb.h)
// and the linear "over" gives Y_b + g·(Y_s − Y_b), so
//   g(c) = (dec(E(c)) − Y_b) / (Y_s − Y_b),     g(0) = 0, g(1) = 1, monotone.
// Dark on light, g(c) ≥ c (fuller borders: thin dark lines keep their weight); light on dark,
// g(c) ≤ c (a linear border would glow wider than a viewer's). Where the pixel is fully covered
// (g = 1) nothing changes: opacity, the fade cue, faces, glow and trails stay in linear light.
//
// The curve is one per stroke style, folded into the profile's table, so it costs nothing per
// pixel and every compositor and kernel (portable, AVX2) reads the same values. It is exact for a
// grey stroke at the typical alpha over the background; elsewhere (colours: by luminance; other
// alphas along the fade cue; strokes over strokes) it is the nearest one curve can do. Identity
// over a background that is not opaque (a viewer's backdrop is unknown), or when the stroke's
// luminance is within kFlat of the background's.
//
// The typical alpha: opacity, × (1 − ½·strength) with the fade cue (its mean over the depth range);
// the typical colour: the style's, mixed halfway to depth_color with the hue cue.

#include <ndrender/scene/scene.h>

namespace ndr {

class StrokeTone {
 public:
  static constexpr float kFlat = 1e-4f;

  StrokeTone() = default;  // identity: coverage as filtered
  StrokeTone(float stroke_luminance, float background_luminance);

  bool identity() const { return identity_; }
  float apply(float coverage) const;

 private:
  bool identity_ = true;
  float stroke_ = 0, background_ = 0;
  float stroke_encoded_ = 0, background_encoded_ = 0;
};

// Relative luminance of a linear colour (Rec. 709 / sRGB primaries).
float luminance(const LinearRgb& c);

// The tone of strokes of `color` drawn with `style` over the scene's background.
StrokeTone stroke_tone(const LinearRgb& color, const ObjectStyle& style,
                       const ImageSettings& image);

}  // namespace ndr
