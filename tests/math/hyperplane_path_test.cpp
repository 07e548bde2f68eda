// A moving cut (math/hyperplane_path.h): the normal along the great circle between keys, the
// offset linear, both timed by the key's easing, holding outside the keys.
#include <gtest/gtest.h>
#include <ndrender/math/hyperplane_path.h>

#include <cmath>

#include "math/rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::kPi;

TEST(HyperplanePath, FollowsTheGreatCircleAndMovesTheOffsetLinearly) {
  const Eigen::Vector4d a(0, 0, 0, 1), b(1, 0, 0, 0);
  const HyperplanePath path({{0.0, {a, -1.0}, {}}, {10.0, {b, 1.0}, {}}});
  for (int i = 0; i <= 10; ++i) {
    const Hyperplane h = path.at(i);
    const double angle = kPi / 2 * i / 10;
    // Rounding of a few sines: 1e-15.
    EXPECT_NEAR((h.normal - (std::cos(angle) * a + std::sin(angle) * b)).norm(), 0, 1e-15);
    EXPECT_NEAR(h.offset, -1.0 + 0.2 * i, 1e-15);
  }
  EXPECT_EQ(path.at(-5).normal, a);  // holds before the first key
  EXPECT_EQ(path.at(50).offset, 1.0);
}

TEST(HyperplanePath, TimesTheSegmentByTheKeysEasing) {
  const Eigen::Vector3d n(0, 0, 1);
  const HyperplanePath path({{0.0, {n, 0.0}, {}}, {1.0, {n, 1.0}, Easing::smooth()}});
  const Easing smooth = Easing::smooth();
  for (const double t : {0.1, 0.25, 0.5, 0.9}) EXPECT_NEAR(path.at(t).offset, smooth(t), 1e-15);
  EXPECT_EQ(path.at(0.3).normal, Eigen::VectorXd(n));  // the same normal: no turn at all
}

TEST(HyperplanePath, NearlyEqualNormalsStayUnit) {
  const Eigen::Vector3d a(1, 0, 0), b(1, 1e-13, 0);
  const HyperplanePath path({{0.0, {a, 0.0}, {}}, {1.0, {b.normalized(), 0.0}, {}}});
  EXPECT_NEAR(path.at(0.5).normal.norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace ndr
