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
// The curve is folded into the coverage profile's table, so it costs nothing per pixel and every
// compositor and kernel (portable, AVX2) reads the same values. It is exact for a grey stroke
// over the background at the alpha and colour it is made for; elsewhere (colours: by luminance;
// strokes over strokes; the cue's change along one edge) it is the nearest one curve can do.
// Identity over a background that is not opaque (a viewer's backdrop is unknown), when the
// stroke's luminance is within kFlat of the background's, and for translucent styles (typical
// alpha below kMinAlpha = ½): a dense wireframe drawn as a glow of thousands of faint strokes a
// pixel looks like their sum, which no viewer's per-stroke blend matches anyway, and in linear
// light its middle becomes opaque to float rounding soon enough for the strokes behind to be
// skipped (stroke_transmittance.h; with the curve the 20-cube at opacity 0.08 took 17 % more time).
//
// The typical alpha: opacity, × (1 − ½·strength) with the fade cue (its mean over the depth
// range); the typical colour: the style's, mixed halfway to depth_color with the hue cue. With a
// depth cue the alpha and colour change with depth, and so does the curve (dark on white, g at
// alpha 1 is far fuller than at 0.4): the depth range is cut into kToneLevels levels, and a stroke
// takes the curve made for the cue at the middle of its level (stroke_tone_at, at
// tone_level_depth(tone_level(f)) for the depth fraction f of its midpoint), so the curve's alpha
// is within strength/(2·kToneLevels) of the stroke's midpoint alpha.

#include <ndrender/scene/scene.h>

namespace ndr {

class StrokeTone {
 public:
  static constexpr float kFlat = 1e-4f;
  // Strokes whose typical alpha is below this stay linear (identity).
  static constexpr float kMinAlpha = 0.5f;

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

// The tone of strokes of `color` drawn with `style` over the scene's background, at the typical
// alpha and colour (identity for translucent styles).
StrokeTone stroke_tone(const LinearRgb& color, const ObjectStyle& style,
                       const ImageSettings& image);

// The tone at depth fraction f (0 near … 1 far: the cue's alpha and colour there), whatever the
// alpha (callers keep stroke_tone's identity for translucent styles).
StrokeTone stroke_tone_at(const LinearRgb& color, const ObjectStyle& style,
                          const ImageSettings& image, float depth_fraction);

// The depth levels of the tone: level i holds depth fractions [i, i + 1)/kToneLevels.
inline constexpr int kToneLevels = 8;
int tone_level(float depth_fraction);
float tone_level_depth(int level);  // the middle of level `level`

}  // namespace ndr
