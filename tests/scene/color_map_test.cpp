#include <gtest/gtest.h>
#include <ndrender/core/srgb.h>
#include <ndrender/scene/color_map.h>

namespace ndr {
namespace {

// The ends of each map are its table's first and last entries (decoded to linear light), and
// the middle lies between entries 127 and 128. Tolerance 1e-6: float rounding of the decode.
TEST(ColorMap, EndsAreTheTablesEnds) {
  const LinearRgb v0 = sample_color_map(ColorMapKind::kViridis, 0.0);
  EXPECT_NEAR(v0.r, srgb_decode(0.267004), 1e-6);
  EXPECT_NEAR(v0.b, srgb_decode(0.329415), 1e-6);
  const LinearRgb v1 = sample_color_map(ColorMapKind::kViridis, 1.0);
  EXPECT_NEAR(v1.r, srgb_decode(kViridisTable[255][0]), 1e-6);
  EXPECT_NEAR(v1.g, srgb_decode(kViridisTable[255][1]), 1e-6);
  // Clamped outside [0, 1].
  EXPECT_EQ(sample_color_map(ColorMapKind::kMagma, 2.0).g,
            sample_color_map(ColorMapKind::kMagma, 1.0).g);
  EXPECT_EQ(sample_color_map(ColorMapKind::kCividis, -1.0).b,
            sample_color_map(ColorMapKind::kCividis, 0.0).b);
  const LinearRgb mid = sample_color_map(ColorMapKind::kCividis, 0.5);
  const float lo = srgb_decode(kCividisTable[127][1]), hi = srgb_decode(kCividisTable[128][1]);
  EXPECT_GE(mid.g, std::min(lo, hi));
  EXPECT_LE(mid.g, std::max(lo, hi));
}

TEST(ColorMap, OkabeItoHasEightColoursBlackLast) {
  const auto& p = okabe_ito_palette();
  ASSERT_EQ(p.size(), 8u);
  EXPECT_NEAR(p[0].r, srgb_decode(230 / 255.0), 1e-6);  // orange E69F00
  EXPECT_EQ(p[7].r + p[7].g + p[7].b, 0.0f);
}

TEST(ColorMap, NamesParse) {
  for (const std::string& name : color_map_names()) EXPECT_TRUE(parse_color_map(name)) << name;
  EXPECT_FALSE(parse_color_map("jet"));
}

}  // namespace
}  // namespace ndr
