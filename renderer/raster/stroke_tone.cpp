#include <ndrender/core/srgb.h>
#include <ndrender/raster/stroke_tone.h>

#include <algorithm>
#include <cmath>

namespace ndr {

namespace {
constexpr float kFadeShare = 0.5f;  // the fade cue's mean over the depth range
}  // namespace

StrokeTone::StrokeTone(float stroke_luminance, float background_luminance)
    : identity_(std::abs(stroke_luminance - background_luminance) < kFlat),
      stroke_(stroke_luminance),
      background_(background_luminance),
      stroke_encoded_(srgb_encode(stroke_luminance)),
      background_encoded_(srgb_encode(background_luminance)) {}

float StrokeTone::apply(float coverage) const {
  if (identity_) return coverage;
  // Exactly 0 and 1 at the ends (the sRGB round trip is not exact in float): a fully covered
  // pixel stays fully covered.
  if (coverage <= 0.0f) return 0.0f;
  if (coverage >= 1.0f) return 1.0f;
  const double c = coverage;
  const double shown = srgb_decode(c * stroke_encoded_ + (1.0 - c) * background_encoded_);
  return static_cast<float>(std::clamp((shown - background_) / (stroke_ - background_), 0.0, 1.0));
}

float luminance(const LinearRgb& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

StrokeTone stroke_tone(const LinearRgb& color, const ObjectStyle& style,
                       const ImageSettings& image) {
  if (image.background_alpha < 1.0f) return {};
  const float k = std::clamp(style.depth_cue_strength, 0.0f, 1.0f);
  float alpha = std::clamp(style.opacity, 0.0f, 1.0f);
  LinearRgb c = color;
  if (style.depth_cue == DepthCue::kFade) alpha *= 1.0f - kFadeShare * k;
  if (style.depth_cue == DepthCue::kHue) {
    const float h = 0.5f * k;
    c = {c.r + h * (style.depth_color.r - c.r), c.g + h * (style.depth_color.g - c.g),
         c.b + h * (style.depth_color.b - c.b)};
  }
  const float background = luminance(image.background);
  return {background + alpha * (luminance(c) - background), background};
}

}  // namespace ndr
