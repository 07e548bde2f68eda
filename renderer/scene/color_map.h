#pragma once
// ColorMap: colours from data, for the scene keys "color_by" and "color_map".
//
//  - Categories take a qualitative palette: Okabe–Ito (M. Okabe and K. Ito, "Color Universal
//    Design", 2008), distinguishable with the common colour-vision deficiencies. Its eight colours
//    in the published order, except that black comes last (it would vanish on ndrender's default
//    dark background): orange, sky blue, bluish green, yellow, blue, vermillion, reddish purple,
//    black. More categories than colours is an error (the scene builder's).
//  - Numbers take a perceptually uniform map, viridis, magma or cividis, from their published
//    256-entry tables (color_map_tables.cpp names the source): t ∈ [0, 1] picks a point between
//    entries, interpolated linearly in the tables' sRGB-encoded values (as matplotlib does), then
//    decoded to linear light.

#include <ndrender/scene/scene.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

// "okabe-ito", "viridis", "magma", "cividis".
const std::vector<std::string>& color_map_names();
std::optional<ColorMapKind> parse_color_map(const std::string& name);
inline bool is_qualitative(ColorMapKind kind) { return kind == ColorMapKind::kOkabeIto; }

// The palette's colours (Okabe–Ito: 8), linear light.
const std::vector<LinearRgb>& okabe_ito_palette();

// A numeric map at t (clamped to [0, 1]), linear light.
LinearRgb sample_color_map(ColorMapKind kind, double t);

extern const std::array<std::array<float, 3>, 256> kViridisTable;
extern const std::array<std::array<float, 3>, 256> kMagmaTable;
extern const std::array<std::array<float, 3>, 256> kCividisTable;

}  // namespace ndr
