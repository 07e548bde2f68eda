#pragma once
// The one composite of the transmittance paths (stroke_transmittance.h, face_transmittance.h):
// a pixel under strokes or faces of one straight colour c, which left it the transmittance
// T = Π(1 − αᵢ), becomes
//
//   C' = c̄·(1 − T) + C·T,   c̄ = (c, 1)        (premultiplied linear RGBA; maths notes §8)
//
// whatever the order they were drawn in. Where T = 1 it leaves C exactly (channels are ≥ 0).

#include <ndrender/scene/scene.h>

namespace ndr {

// Four floats that the compiler keeps in one SIMD register (GCC/Clang vector extension).
using TransmittanceColor = float __attribute__((vector_size(16)));

inline TransmittanceColor transmittance_color(const LinearRgb& color) {
  return TransmittanceColor{color.r, color.g, color.b, 1.0f};
}

// C' for the colour `c_bar` (transmittance_color) over `under`.
inline TransmittanceColor transmittance_composite(TransmittanceColor c_bar,
                                                  TransmittanceColor under, float t) {
  return c_bar * (1.0f - t) + under * t;
}

// The same in place, on the four floats of one pixel.
inline void composite_transmittance(float* pixel, TransmittanceColor c_bar, float t) {
  TransmittanceColor c;
  __builtin_memcpy(&c, pixel, sizeof c);
  c = transmittance_composite(c_bar, c, t);
  __builtin_memcpy(pixel, &c, sizeof c);
}

}  // namespace ndr
