#include <ndrender/core/simd.h>
#include <ndrender/core/srgb.h>

#include <algorithm>
#include <cmath>

#if NDRENDER_X86_SIMD
#include <emmintrin.h>
#endif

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

SrgbQuantizer::SrgbQuantizer() : sse2_(simd_level() >= SimdLevel::kSse2) {
  for (int i = 0; i < kTableSize; ++i) {
    const float encoded =
        srgb_encode(static_cast<float>(static_cast<double>(i) / (1 << kTableBits)));
    table_[i] = encoded;
    table8_[i] = static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
  }
}

void SrgbQuantizer::rgb_to_uint8(const float* px, std::uint8_t* out) const {
#if NDRENDER_X86_SIMD
  if (!sse2_) {
    out[0] = to_uint8(px[0]);
    out[1] = to_uint8(px[1]);
    out[2] = to_uint8(px[2]);
    return;
  }
  // scaled = L·2^16 + 0.5, then clamped to [0, 2^16]: max(NaN, 0) is 0 (maxps returns its second
  // operand when either is NaN), as index() sends NaN to 0; truncation then gives index().
  const __m128 scaled = _mm_add_ps(
      _mm_mul_ps(_mm_loadu_ps(px), _mm_set1_ps(float(1 << kTableBits))), _mm_set1_ps(0.5f));
  const __m128 clamped =
      _mm_min_ps(_mm_max_ps(scaled, _mm_setzero_ps()), _mm_set1_ps(float(kTableSize - 1)));
  alignas(16) std::int32_t i[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(i), _mm_cvttps_epi32(clamped));
  out[0] = table8_[i[0]];
  out[1] = table8_[i[1]];
  out[2] = table8_[i[2]];
#else
  out[0] = to_uint8(px[0]);
  out[1] = to_uint8(px[1]);
  out[2] = to_uint8(px[2]);
#endif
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
