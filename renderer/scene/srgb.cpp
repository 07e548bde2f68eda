#include "scene/srgb.h"

#include <cmath>

namespace ndr {

float linear_from_srgb(double c) {
  // The linear toe of the sRGB curve, below which the power law would have infinite slope.
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

LinearRgb linear_from_srgb(const SrgbColor& c) {
  return {linear_from_srgb(c.r), linear_from_srgb(c.g), linear_from_srgb(c.b)};
}

}  // namespace ndr
