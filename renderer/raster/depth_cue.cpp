#include <ndrender/raster/depth_cue.h>

#include <algorithm>

namespace ndr {

Rgba depth_cued_color(const LinearRgb& base, const ObjectStyle& style, float depth_fraction) {
  const float k =
      std::clamp(style.depth_cue_strength, 0.0f, 1.0f) * std::clamp(depth_fraction, 0.0f, 1.0f);
  const float alpha = std::clamp(style.opacity, 0.0f, 1.0f);
  switch (style.depth_cue) {
    case DepthCue::kNone:
      return premultiplied(base, alpha);
    case DepthCue::kFade:
      return premultiplied(base, alpha * (1.0f - k));
    case DepthCue::kHue: {
      const LinearRgb& d = style.depth_color;
      const LinearRgb mixed{base.r + k * (d.r - base.r), base.g + k * (d.g - base.g),
                            base.b + k * (d.b - base.b)};
      return premultiplied(mixed, alpha);
    }
  }
  return premultiplied(base, alpha);
}

}  // namespace ndr
