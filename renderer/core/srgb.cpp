#include "core/srgb.h"

#include <algorithm>
#include <cmath>

namespace ndr {

float srgb_encode(float linear) {
  if (!(linear == linear)) return 0.0f;  // NaN: no light
  const double l = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  return static_cast<float>(l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055);
}

float srgb_decode(double encoded) {
  const double e = std::clamp(encoded, 0.0, 1.0);
  return static_cast<float>(e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4));
}

const SrgbQuantizer& SrgbQuantizer::instance() {
  static const SrgbQuantizer quantizer;
  return quantizer;
}

SrgbQuantizer::SrgbQuantizer() {
  for (int i = 0; i < kTableSize; ++i) {
    const float encoded =
        srgb_encode(static_cast<float>(static_cast<double>(i) / (1 << kTableBits)));
    table_[i] = encoded;
    table8_[i] = static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
  }
}

std::uint16_t SrgbQuantizer::to_uint16(float linear) const {
  const float scaled = std::clamp(linear, 0.0f, 1.0f) * float(1 << kTableBits);
  if (!(scaled == scaled)) return 0;  // NaN
  const int i = std::min(static_cast<int>(scaled), kTableSize - 2);
  const float frac = scaled - i;
  const float encoded = table_[i] + frac * (table_[i + 1] - table_[i]);
  return static_cast<std::uint16_t>(std::lround(encoded * 65535.0f));
}

}  // namespace ndr
