#include <gtest/gtest.h>
#include <ndrender/core/srgb.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace ndr {
namespace {

TEST(Srgb, ConvertsToLinearLight) {
  EXPECT_EQ(srgb_decode(0.0), 0.0f);
  EXPECT_EQ(srgb_decode(1.0), 1.0f);
  // Reference values of IEC 61966-2-1; 1e-6 is float rounding.
  EXPECT_NEAR(srgb_decode(0.5), 0.2140411, 1e-6);
  EXPECT_NEAR(srgb_decode(0.04045), 0.04045 / 12.92, 1e-7);  // the toe
  EXPECT_NEAR(srgb_decode(128 / 255.0), 0.2158605, 1e-6);
  EXPECT_EQ(srgb_decode(-0.5), 0.0f);  // clamped to [0, 1]
  EXPECT_EQ(srgb_decode(1.5), 1.0f);
}

TEST(Srgb, PixelQuantiserMatchesTheOneSampleQuantiser) {
  // rgb_to_uint8 (SSE2) must give to_uint8's byte for every channel: exactly, at every table
  // index and halfway between, and for what must be clamped (negative, above 1, ±∞, NaN).
  const SrgbQuantizer& q = SrgbQuantizer::instance();
  std::vector<float> values = {0.0f,
                               -0.0f,
                               -1e-9f,
                               -2.0f,
                               1.0f,
                               1.0f + 1e-7f,
                               3.0f,
                               std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity(),
                               std::numeric_limits<float>::quiet_NaN()};
  for (int i = 0; i <= 1 << 16; ++i) {
    values.push_back(float(i) / 65536.0f);
    values.push_back((float(i) + 0.5f) / 65536.0f);
    values.push_back(std::nextafter((float(i) + 0.5f) / 65536.0f, 0.0f));
  }
  for (std::size_t k = 0; k < values.size(); ++k) {
    const float px[4] = {values[k], values[(k * 7 + 1) % values.size()],
                         values[(k * 13 + 2) % values.size()], 0.5f};
    std::uint8_t out[3];
    q.rgb_to_uint8(px, out);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(out[c], q.to_uint8(px[c])) << px[c];
  }
}

}  // namespace
}  // namespace ndr
