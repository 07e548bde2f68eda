#include <ndrender/core/srgb.h>
#include <ndrender/scene/color_map.h>

#include <algorithm>
#include <cmath>

namespace ndr {

const std::vector<std::string>& color_map_names() {
  static const std::vector<std::string> names = {"okabe-ito", "viridis", "magma", "cividis"};
  return names;
}

std::optional<ColorMapKind> parse_color_map(const std::string& name) {
  if (name == "okabe-ito") return ColorMapKind::kOkabeIto;
  if (name == "viridis") return ColorMapKind::kViridis;
  if (name == "magma") return ColorMapKind::kMagma;
  if (name == "cividis") return ColorMapKind::kCividis;
  return std::nullopt;
}

const std::vector<LinearRgb>& okabe_ito_palette() {
  static const std::vector<LinearRgb> palette = [] {
    // sRGB bytes as published (orange E69F00, sky blue 56B4E9, bluish green 009E73, yellow
    // F0E442, blue 0072B2, vermillion D55E00, reddish purple CC79A7, black 000000).
    const int bytes[8][3] = {{230, 159, 0}, {86, 180, 233}, {0, 158, 115},   {240, 228, 66},
                             {0, 114, 178}, {213, 94, 0},   {204, 121, 167}, {0, 0, 0}};
    std::vector<LinearRgb> out;
    for (const auto& c : bytes) {
      out.push_back(
          {srgb_decode(c[0] / 255.0), srgb_decode(c[1] / 255.0), srgb_decode(c[2] / 255.0)});
    }
    return out;
  }();
  return palette;
}

LinearRgb sample_color_map(ColorMapKind kind, double t) {
  const auto& table = kind == ColorMapKind::kMagma     ? kMagmaTable
                      : kind == ColorMapKind::kCividis ? kCividisTable
                                                       : kViridisTable;
  const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (table.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), table.size() - 2);
  const double f = x - static_cast<double>(i);
  LinearRgb c;
  float* out[3] = {&c.r, &c.g, &c.b};
  for (int k = 0; k < 3; ++k) {
    *out[k] = srgb_decode((1 - f) * table[i][k] + f * table[i + 1][k]);
  }
  return c;
}

}  // namespace ndr
