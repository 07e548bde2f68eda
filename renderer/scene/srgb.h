#pragma once
// sRGB → linear light (IEC 61966-2-1): c ≤ 0.04045 ? c/12.92 : ((c + 0.055)/1.055)^2.4.
// Scene files give colours in sRGB (as every colour picker shows them); the framebuffer works in
// linear light (scene.h).

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace ndr {

float linear_from_srgb(double c);  // one component, 0 … 1
LinearRgb linear_from_srgb(const SrgbColor& c);

}  // namespace ndr
