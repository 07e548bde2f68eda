// GaussianPath: keys, segments, holding before and after.
#include <gtest/gtest.h>

#include "gaussian_test_support.h"
#include "math/gaussian_path.h"

namespace ndr {
namespace {

using testing::max_abs_diff;
using testing::random_gaussian;
using testing::seeded_engine;

// Same accuracy argument as the interpolation tests: O(1) entries, backward-stable steps.
constexpr double kTol = 1e-10;

TEST(GaussianPath, HitsKeysHoldsOutsideAndInterpolatesSegments) {
  auto rng = seeded_engine();
  std::vector<GaussianKey> keys = {{0.0, random_gaussian(4, rng)}, {2.0, random_gaussian(4, rng)},
                                   {5.0, random_gaussian(4, rng)}};
  for (GaussianMethod method : all_gaussian_methods()) {
    const GaussianPath path(keys, method);
    for (const GaussianKey& k : keys) {
      EXPECT_LT(max_abs_diff(path.at(k.time).cov, k.gaussian.cov), kTol) << to_string(method) << " t=" << k.time;
      EXPECT_LT(max_abs_diff(path.at(k.time).mean, k.gaussian.mean), kTol);
    }
    EXPECT_EQ(path.at(-3.0).cov, keys[0].gaussian.cov);
    EXPECT_EQ(path.at(9.0).cov, keys[2].gaussian.cov);
    const GaussianInterpolation second(keys[1].gaussian, keys[2].gaussian, method);
    EXPECT_LT(max_abs_diff(path.at(3.5).cov, second.at(0.5).cov), kTol);
    EXPECT_LT(max_abs_diff(path.frame_at(3.5).axes, second.frame_at(0.5).axes), kTol);
  }
}

TEST(GaussianPath, SingleKeyHolds) {
  auto rng = seeded_engine();
  const Gaussian g = random_gaussian(3, rng);
  const GaussianPath path({{1.0, g}});
  EXPECT_EQ(path.at(0.0).cov, g.cov);
  EXPECT_EQ(path.at(7.0).mean, g.mean);
  EXPECT_EQ(path.frame_at(2.0).axis_lengths.size(), 3);
}

TEST(GaussianPath, FrameIsContinuousAcrossTheHold) {
  auto rng = seeded_engine();
  const std::vector<GaussianKey> keys = {{0.0, random_gaussian(3, rng)}, {1.0, random_gaussian(3, rng)}};
  const GaussianPath path(keys);
  EXPECT_LT(max_abs_diff(path.frame_at(-1.0).axes, path.frame_at(1e-12).axes), 1e-9);
  EXPECT_LT(max_abs_diff(path.frame_at(2.0).axes, path.frame_at(1.0 - 1e-12).axes), 1e-9);
}

TEST(GaussianPath, RejectsBadKeys) {
  auto rng = seeded_engine();
  const Gaussian g3 = random_gaussian(3, rng);
  const Gaussian g2 = random_gaussian(2, rng);
  EXPECT_THROW(GaussianPath(std::vector<GaussianKey>{}), InputError);
  EXPECT_THROW(GaussianPath({{0.0, g3}, {0.0, g3}}), InputError);
  EXPECT_THROW(GaussianPath({{1.0, g3}, {0.0, g3}}), InputError);
  EXPECT_THROW(GaussianPath({{0.0, g3}, {1.0, g2}}), InputError);
  Gaussian bad = g3;
  bad.cov(0, 0) = -1;
  EXPECT_THROW(GaussianPath({{0.0, g3}, {1.0, bad}}), InputError);
  EXPECT_THROW(GaussianPath({{std::nan(""), g3}}), InputError);
}

TEST(GaussianPath, EmptyPathIsEmpty) {
  const GaussianPath path;
  EXPECT_EQ(path.at(0.0).mean.size(), 0);
  EXPECT_TRUE(path.keys().empty());
}

}  // namespace
}  // namespace ndr
