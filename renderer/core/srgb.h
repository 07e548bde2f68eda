#pragma once
// sRGB (IEC 61966-2-1): the transfer function both ways, and its quantisation to 8 or 16 bits.
//
//   encode(L) = 12.92·L                     for L ≤ 0.0031308
//             = 1.055·L^(1/2.4) − 0.055     otherwise          (L clamped to [0, 1])
//   decode(c) = c/12.92                     for c ≤ 0.04045    (the linear toe, below which the
//             = ((c + 0.055)/1.055)^2.4     otherwise           power law's slope is infinite)
//
// Scene files give colours in sRGB (as every colour picker shows them); the framebuffer works in
// linear light (scene.h), and frames are encoded only when they are written.
//
// Frames stay linear until they are written; the writer quantises through lookup tables built
// once from the exact formula:
//   8 bit:  a table of 2^16 + 1 entries indexed by round(L·2^16): within 0.03 LSB of
//           round(255·encode(L)) (the formula's slope is at most 12.92).
//   16 bit: the encoded value interpolated linearly in a table of 2^16 + 1 floats (error below
//           0.05 LSB of 16 bits), then rounded.

#include <cstdint>

namespace ndr {

float srgb_encode(float linear);    // exact, clamped to [0, 1]
float srgb_decode(double encoded);  // exact, clamped to [0, 1]

class SrgbQuantizer {
 public:
  static constexpr int kTableBits = 16;
  static constexpr int kTableSize = (1 << kTableBits) + 1;

  static const SrgbQuantizer& instance();  // built on first use, thread-safe

  std::uint8_t to_uint8(float linear) const { return table8_[index(linear)]; }
  // to_uint8 of the first three of px's four floats (a pixel's r, g, b), the indices computed
  // four at a time with SSE2 where there is SSE2 (the same clamping and truncation as index()).
  void rgb_to_uint8(const float* px, std::uint8_t* out) const;
  std::uint16_t to_uint16(float linear) const;

 private:
  SrgbQuantizer();
  static int index(float linear) {
    // NaN and negative values go to 0, values above 1 to the top entry.
    const float scaled = linear * float(1 << kTableBits) + 0.5f;
    if (!(scaled > 0.0f)) return 0;
    if (scaled >= float(kTableSize - 1)) return kTableSize - 1;
    return static_cast<int>(scaled);
  }
  std::uint8_t table8_[kTableSize];
  bool sse2_ = false;  // rgb_to_uint8 through SSE2 (core/simd.h): the same bytes
  float table_[kTableSize];
};

}  // namespace ndr
