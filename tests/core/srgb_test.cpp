#include "core/srgb.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ndr
