// The Bhattacharyya distance (method.md §5) against closed forms.
#include <gtest/gtest.h>
#include <ndrender/math/bhattacharyya.h>

#include <cmath>

#include "gaussian_test_support.h"

namespace ndr {
namespace {

using testing::random_gaussian;
using testing::seeded_engine;

Gaussian one_d(double mean, double variance) {
  return {Eigen::VectorXd::Constant(1, mean), Eigen::MatrixXd::Constant(1, 1, variance)};
}

// Relative 1e-13: a handful of roundings in a Cholesky factor and two logs of O(1) numbers.
constexpr double kRel = 1e-13;

TEST(Bhattacharyya, OneDimensionalClosedForm) {
  for (const auto& [m0, v0, m1, v1] :
       {std::tuple{0.0, 1.0, 1.0, 1.0}, std::tuple{-2.0, 0.5, 3.0, 4.0},
        std::tuple{1.0, 1e-3, 1.0, 10.0}, std::tuple{5.0, 2.0, -5.0, 0.1}}) {
    // D = (μ₁−μ₀)² / (4(σ₀²+σ₁²)) + ½ ln((σ₀²+σ₁²) / (2σ₀σ₁))
    const double expected = (m1 - m0) * (m1 - m0) / (4 * (v0 + v1)) +
                            0.5 * std::log((v0 + v1) / (2 * std::sqrt(v0 * v1)));
    EXPECT_NEAR(bhattacharyya_distance(one_d(m0, v0), one_d(m1, v1)), expected, kRel * expected);
  }
}

TEST(Bhattacharyya, EqualCovariancesGiveAEighthOfTheMahalanobisDistance) {
  auto rng = seeded_engine();
  for (int n : {2, 3, 5, 8}) {
    const Gaussian g0 = random_gaussian(n, rng);
    Gaussian g1 = random_gaussian(n, rng);
    g1.cov = g0.cov;
    const Eigen::VectorXd d = g1.mean - g0.mean;
    const double expected = d.dot(g0.cov.inverse() * d) / 8;
    EXPECT_NEAR(bhattacharyya_distance(g0, g1), expected, 1e-12 * expected) << "n=" << n;
  }
}

TEST(Bhattacharyya, EqualMeansGiveTheDeterminantTerm) {
  auto rng = seeded_engine();
  for (int n : {2, 3, 5, 8}) {
    const Gaussian g0 = random_gaussian(n, rng);
    Gaussian g1 = random_gaussian(n, rng);
    g1.mean = g0.mean;
    const double expected = 0.5 * std::log((0.5 * (g0.cov + g1.cov)).determinant() /
                                           std::sqrt(g0.cov.determinant() * g1.cov.determinant()));
    EXPECT_NEAR(bhattacharyya_distance(g0, g1), expected, 1e-12 * expected) << "n=" << n;
  }
}

// Σ₀ = aI, Σ₁ = bI in 256-D: det Σ underflows to 0 for a = 1e-3 (1e-768), but the distance is
// D = |Δμ|²/(4(a+b)) + (n/2) ln((a+b)/(2√(ab))).
TEST(Bhattacharyya, HighDimensionalScaledIdentitiesDoNotUnderflow) {
  const int n = 256;
  const double a = 1e-3, b = 4e-3;
  Gaussian g0{Eigen::VectorXd::Zero(n), a * Eigen::MatrixXd::Identity(n, n)};
  Gaussian g1{Eigen::VectorXd::Constant(n, 0.01), b * Eigen::MatrixXd::Identity(n, n)};
  const double expected =
      g1.mean.squaredNorm() / (4 * (a + b)) + 0.5 * n * std::log((a + b) / (2 * std::sqrt(a * b)));
  // 256 log terms summed: relative 1e-12.
  EXPECT_NEAR(bhattacharyya_distance(g0, g1), expected, 1e-12 * expected);
}

TEST(Bhattacharyya, IsSymmetricZeroOnEqualAndAffineInvariant) {
  auto rng = seeded_engine();
  std::normal_distribution<double> normal;
  for (int n : {1, 2, 4, 7}) {
    const Gaussian g0 = random_gaussian(n, rng);
    const Gaussian g1 = random_gaussian(n, rng);
    const double d = bhattacharyya_distance(g0, g1);
    EXPECT_GT(d, 0);
    EXPECT_NEAR(bhattacharyya_distance(g1, g0), d, kRel * d);
    EXPECT_NEAR(bhattacharyya_distance(g0, g0), 0.0, 1e-14);
    const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n) +
                              0.3 * Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
    const Eigen::VectorXd shift = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    const Gaussian h0{a * g0.mean + shift, symmetrized(a * g0.cov * a.transpose())};
    const Gaussian h1{a * g1.mean + shift, symmetrized(a * g1.cov * a.transpose())};
    // A is well conditioned (I + 0.3·noise); the affine change costs a few digits at most.
    EXPECT_NEAR(bhattacharyya_distance(h0, h1), d, 1e-10 * d) << "n=" << n;
  }
}

TEST(Bhattacharyya, RejectsBadInputs) {
  EXPECT_THROW(bhattacharyya_distance(one_d(0, 1),
                                      Gaussian{Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity()}),
               InputError);
  EXPECT_THROW(bhattacharyya_distance(one_d(0, 1), one_d(0, -1)), InputError);
  EXPECT_THROW(bhattacharyya_distance(one_d(0, 1), one_d(std::nan(""), 1)), InputError);
}

}  // namespace
}  // namespace ndr
