// GaussianPath: keys, segments, holding before and after.
#include <gtest/gtest.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/gaussian_path.h>
#include <ndrender/math/rotation_power.h>

#include "gaussian_test_support.h"

namespace ndr {
namespace {

using testing::max_abs_diff;
using testing::random_gaussian;
using testing::seeded_engine;

// Same accuracy argument as the interpolation tests: O(1) entries, backward-stable steps.
constexpr double kPathTol = 1e-10;

TEST(GaussianPath, HitsKeysHoldsOutsideAndInterpolatesSegments) {
  auto rng = seeded_engine();
  std::vector<GaussianKey> keys = {{0.0, random_gaussian(4, rng)},
                                   {2.0, random_gaussian(4, rng)},
                                   {5.0, random_gaussian(4, rng)}};
  for (GaussianMethod method : all_gaussian_methods()) {
    const GaussianPath path(keys, method);
    for (const GaussianKey& k : keys) {
      EXPECT_LT(max_abs_diff(path.at(k.time).cov, k.gaussian.cov), kPathTol)
          << to_string(method) << " t=" << k.time;
      EXPECT_LT(max_abs_diff(path.at(k.time).mean, k.gaussian.mean), kPathTol);
    }
    EXPECT_EQ(path.at(-3.0).cov, keys[0].gaussian.cov);
    EXPECT_EQ(path.at(9.0).cov, keys[2].gaussian.cov);
    const GaussianInterpolation second(keys[1].gaussian, keys[2].gaussian, method);
    EXPECT_LT(max_abs_diff(path.at(3.5).cov, second.at(0.5).cov), kPathTol);
    EXPECT_LT(max_abs_diff(path.frame_at(3.5).axes, second.frame_at(0.5).axes), kPathTol);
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
  const std::vector<GaussianKey> keys = {{0.0, random_gaussian(3, rng)},
                                         {1.0, random_gaussian(3, rng)}};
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

// ---- spline paths (the object's "interpolation" applied to Gaussian keys) --------------------

constexpr RotationInterpolation kGaussianSplines[] = {RotationInterpolation::kCatmullRom,
                                                      RotationInterpolation::kBSpline};
constexpr GaussianMethod kFrameMethods[] = {GaussianMethod::kPaper, GaussianMethod::kPaperMatched};

std::vector<GaussianKey> random_keys(int n, int count, std::mt19937_64& rng) {
  std::vector<GaussianKey> keys;
  for (int i = 0; i < count; ++i)
    keys.push_back({2.0 * i + 0.5 * (i % 2), random_gaussian(n, rng)});
  return keys;
}

// The axes' body angular velocity over [t, t + h]: log(A(t)ᵀ A(t + h)) / h, as in the rotation
// spline tests; and the velocity of the stacked mean and axis lengths.
Eigen::MatrixXd axes_velocity(const GaussianPath& path, double t, double h) {
  const Eigen::MatrixXd a = path.frame_at(t).axes;
  const Eigen::MatrixXd b = path.frame_at(t + h).axes;
  return RotationPower(a.transpose() * b, RotationTolerance{1e-8}).log() / h;
}
Eigen::VectorXd shape_velocity(const GaussianPath& path, double t, double h) {
  const GaussianFrame a = path.frame_at(t), b = path.frame_at(t + h);
  Eigen::VectorXd d(2 * a.mean.size());
  d << (b.mean - a.mean) / h, (b.axis_lengths - a.axis_lengths) / h;
  return d;
}

class GaussianSplineDims : public ::testing::TestWithParam<int> {};

// With two keys every scheme is the paper's eqs. 16-19 (the same matching, the same geodesic).
// 1e-10: both sides are a handful of backward-stable O(1) products and one Schur decomposition.
TEST_P(GaussianSplineDims, TwoKeysGiveThePapersInterpolation) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const std::vector<GaussianKey> keys = {{0.0, random_gaussian(n, rng)},
                                         {3.0, random_gaussian(n, rng)}};
  for (GaussianMethod method : kFrameMethods) {
    const GaussianInterpolation paper(keys[0].gaussian, keys[1].gaussian, method);
    for (RotationInterpolation scheme : kGaussianSplines) {
      const GaussianPath path(keys, method, scheme);
      for (double x : {0.0, 0.2, 0.5, 0.9, 1.0}) {
        EXPECT_LT(max_abs_diff(path.at(3.0 * x).cov, paper.at(x).cov), 1e-10)
            << to_string(method) << " " << to_string(scheme) << " x=" << x;
        EXPECT_LT(max_abs_diff(path.at(3.0 * x).mean, paper.at(x).mean), 1e-12);
      }
    }
  }
}

// The interpolating scheme passes through every key; the B-spline through the first and last.
TEST_P(GaussianSplineDims, CatmullRomHitsEveryKeyBSplineItsEnds) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const auto keys = random_keys(n, 5, rng);
  for (GaussianMethod method : kFrameMethods) {
    const GaussianPath catmull(keys, method, RotationInterpolation::kCatmullRom);
    for (const GaussianKey& k : keys) {
      EXPECT_LT(max_abs_diff(catmull.at(k.time).cov, k.gaussian.cov), 1e-10) << "t=" << k.time;
      EXPECT_LT(max_abs_diff(catmull.at(k.time).mean, k.gaussian.mean), 1e-12);
    }
    const GaussianPath bspline(keys, method, RotationInterpolation::kBSpline);
    for (const GaussianKey* k : {&keys.front(), &keys.back()}) {
      EXPECT_LT(max_abs_diff(bspline.at(k->time).cov, k->gaussian.cov), 1e-10);
    }
    // Holds outside the keys.
    EXPECT_LT(max_abs_diff(catmull.at(-5.0).cov, keys.front().gaussian.cov), 1e-10);
    EXPECT_LT(max_abs_diff(bspline.at(99.0).cov, keys.back().gaussian.cov), 1e-10);
  }
}

// C¹ at the keys: the one-sided finite-difference velocities of the axes (in so(n)) and of the
// mean and axis lengths agree. Same step and bound as the rotation spline tests: with h = 1e-5
// the two estimates differ by O(h·acceleration) ≈ 1e-4 on a smooth curve, while a kink gives O(1);
// the piecewise paper path is checked first to show the test can fail.
TEST_P(GaussianSplineDims, VelocityIsContinuousAtKeys) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const auto keys = random_keys(n, 5, rng);
  const double h = 1e-5;
  auto jump = [&](const GaussianPath& path) {
    double j = 0;
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
      const double t = keys[i].time;
      j = std::max(j, max_abs_diff(axes_velocity(path, t - h, h), axes_velocity(path, t, h)));
      j = std::max(j, max_abs_diff(shape_velocity(path, t - h, h), shape_velocity(path, t, h)));
    }
    return j;
  };
  EXPECT_GT(jump(GaussianPath(keys, GaussianMethod::kPaper)), 0.05)
      << "the piecewise path has kinks";
  for (GaussianMethod method : kFrameMethods) {
    for (RotationInterpolation scheme : kGaussianSplines) {
      EXPECT_LE(jump(GaussianPath(keys, method, scheme)), 2e-3)
          << to_string(method) << " " << to_string(scheme) << ", n = " << n;
    }
  }
}

// Σ(t) = A Λ Aᵀ stays symmetric positive definite and its axes stay in SO(n) (1e-12·n, the
// foundation's bound for rotations).
TEST_P(GaussianSplineDims, StaysPositiveDefiniteWithRotationAxes) {
  const int n = GetParam();
  auto rng = seeded_engine();
  const auto keys = random_keys(n, 4, rng);
  for (RotationInterpolation scheme : kGaussianSplines) {
    const GaussianPath path(keys, GaussianMethod::kPaper, scheme);
    for (double t = keys.front().time; t <= keys.back().time; t += 0.37) {
      const Gaussian g = path.at(t);
      EXPECT_EQ(g.cov, g.cov.transpose());
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(g.cov);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "t=" << t;
      const Eigen::MatrixXd a = path.frame_at(t).axes;
      EXPECT_LT(max_abs_diff(a.transpose() * a, Eigen::MatrixXd::Identity(n, n)), 1e-12 * n);
      EXPECT_NEAR(a.determinant(), 1.0, 1e-12 * n);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, GaussianSplineDims, ::testing::Values(3, 4, 7, 16));

TEST(GaussianSpline, NeedsAFrameBasedMethod) {
  auto rng = seeded_engine();
  const auto keys = random_keys(3, 3, rng);
  for (GaussianMethod method :
       {GaussianMethod::kLinear, GaussianMethod::kLogEuclidean, GaussianMethod::kAffineInvariant,
        GaussianMethod::kBuresWasserstein}) {
    EXPECT_THROW(GaussianPath(keys, method, RotationInterpolation::kCatmullRom), InputError)
        << to_string(method);
    EXPECT_NO_THROW(GaussianPath(keys, method, RotationInterpolation::kGeodesic));
  }
}

}  // namespace
}  // namespace ndr
