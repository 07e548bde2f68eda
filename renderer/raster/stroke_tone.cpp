#include <ndrender/core/srgb.h>
#include <ndrender/raster/stroke_tone.h>

#include <algorithm>
#include <cmath>

namespace ndr {

namespace {
constexpr float kTypicalDepth = 0.5f;  // the cue's mean over the depth range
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

StrokeTone stroke_tone_at(const LinearRgb& color, const ObjectStyle& style,
                          const ImageSettings& image, float depth_fraction) {
  if (image.background_alpha < 1.0f) return {};
  const float k =
      std::clamp(style.depth_cue_strength, 0.0f, 1.0f) * std::clamp(depth_fraction, 0.0f, 1.0f);
  float alpha = std::clamp(style.opacity, 0.0f, 1.0f);
  LinearRgb c = color;
  if (style.depth_cue == DepthCue::kFade) alpha *= 1.0f - k;
  if (style.depth_cue == DepthCue::kHue) {
    c = {c.r + k * (style.depth_color.r - c.r), c.g + k * (style.depth_color.g - c.g),
         c.b + k * (style.depth_color.b - c.b)};
  }
  const float background = luminance(image.background);
  return {background + alpha * (luminance(c) - background), background};
}

StrokeTone stroke_tone(const LinearRgb& color, const ObjectStyle& style,
                       const ImageSettings& image) {
  float alpha = std::clamp(style.opacity, 0.0f, 1.0f);
  if (style.depth_cue == DepthCue::kFade)
    alpha *= 1.0f - kTypicalDepth * std::clamp(style.depth_cue_strength, 0.0f, 1.0f);
  if (alpha < StrokeTone::kMinAlpha) return {};
  return stroke_tone_at(color, style, image, kTypicalDepth);
}

int tone_level(float depth_fraction) {
  const float f = std::clamp(depth_fraction, 0.0f, 1.0f);
  return std::min(kToneLevels - 1, static_cast<int>(f * kToneLevels));
}

float tone_level_depth(int level) { return (static_cast<float>(level) + 0.5f) / kToneLevels; }

}  // namespace ndr
