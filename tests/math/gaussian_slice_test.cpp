// The section of a Gaussian's ellipsoid by a hyperplane (math/gaussian_slice.h): the conditional
// Gaussian on the hyperplane by the Schur complement, against the textbook formulas, and its
// ellipsoid on both the hyperplane and the n-D ellipsoid.
#include <gtest/gtest.h>
#include <ndrender/math/gaussian_slice.h>
#include <ndrender/math/orthonormal_complement.h>

#include "math/gaussian_test_support.h"

namespace ndr {
namespace {

using testing::max_abs_diff;
using testing::random_gaussian;
using testing::seeded_engine;

// Entries of Σ are at most 3 and the formulas a few products of n ≤ 8 terms: rounding is about
// 10·n·ε·3 ≈ 5e-14, so 1e-12 leaves a margin of 20 and still catches any wrong term.
constexpr double kTolerance = 1e-12;

Eigen::VectorXd random_unit(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); }).normalized();
}

TEST(GaussianSlice, IsTheConditionalGaussianOfTheSchurComplement) {
  auto rng = seeded_engine();
  std::normal_distribution<double> normal;
  for (int n = 2; n <= 8; ++n) {
    for (int trial = 0; trial < 50; ++trial) {
      const Gaussian g = random_gaussian(n, rng);
      const Hyperplane h{random_unit(n, rng), 0.0};
      const Eigen::VectorXd su = g.cov * h.normal;
      const double s_ss = h.normal.dot(su);
      const double offset = h.normal.dot(g.mean) + normal(rng) * std::sqrt(s_ss);
      const GaussianSlice slice = slice_gaussian(g, Hyperplane{h.normal, offset});
      // In n-D: E[x | u·x = d] = μ + Σu (d − u·μ)/σ_ss, Cov = Σ − Σu uᵀΣ/σ_ss.
      const double delta = offset - h.normal.dot(g.mean);
      const Eigen::VectorXd mean = g.mean + su * (delta / s_ss);
      const Eigen::MatrixXd cov = g.cov - su * su.transpose() / s_ss;
      EXPECT_LT(max_abs_diff(slice.origin + slice.basis * slice.conditional.mean, mean), kTolerance)
          << "n = " << n;
      EXPECT_LT(max_abs_diff(slice.basis * slice.conditional.cov * slice.basis.transpose(), cov),
                kTolerance)
          << "n = " << n;
      EXPECT_NEAR(slice.level_drop, delta * delta / s_ss, kTolerance);
      EXPECT_LT(max_abs_diff(slice.basis.transpose() * slice.basis,
                             Eigen::MatrixXd::Identity(n - 1, n - 1)),
                kTolerance);
      EXPECT_LT((slice.basis.transpose() * h.normal).cwiseAbs().maxCoeff(), kTolerance);
    }
  }
}

// Cut at x_k = d: the textbook block form, Σ₁₁ − Σ₁₂ Σ₂₂⁻¹ Σ₂₁ with block 2 the coordinate k.
TEST(GaussianSlice, AtACoordinateIsTheBlockSchurComplement) {
  auto rng = seeded_engine();
  const int n = 5;
  for (int k = 0; k < n; ++k) {
    const Gaussian g = random_gaussian(n, rng);
    const double d = g.mean[k] + 0.7;
    const GaussianSlice slice = slice_gaussian(g, Hyperplane{Eigen::VectorXd::Unit(n, k), d});
    // The basis of e_k⊥ is the other unit vectors in order (orthonormal_complement.h).
    std::vector<int> rest;
    for (int i = 0; i < n; ++i)
      if (i != k) rest.push_back(i);
    Eigen::MatrixXd s11(n - 1, n - 1);
    Eigen::VectorXd s12(n - 1), mu1(n - 1);
    for (int a = 0; a < n - 1; ++a) {
      mu1[a] = g.mean[rest[a]];
      s12[a] = g.cov(rest[a], k);
      for (int b = 0; b < n - 1; ++b) s11(a, b) = g.cov(rest[a], rest[b]);
    }
    const double s22 = g.cov(k, k);
    EXPECT_LT(max_abs_diff(slice.basis.cwiseAbs(),
                           orthonormal_complement(Eigen::VectorXd::Unit(n, k)).cwiseAbs()),
              kTolerance);
    EXPECT_LT(max_abs_diff(slice.conditional.cov, s11 - s12 * s12.transpose() / s22), kTolerance)
        << "k = " << k;
    EXPECT_LT(max_abs_diff(slice.conditional.mean, mu1 + s12 * (d - g.mean[k]) / s22), kTolerance)
        << "k = " << k;
  }
}

// Points of the section's ellipsoid at k′ standard deviations lie on H and on the n-D ellipsoid
// at k: (x − μ)ᵀΣ⁻¹(x − μ) = k².
TEST(GaussianSlice, SectionEllipsoidLiesOnTheHyperplaneAndTheEllipsoid) {
  auto rng = seeded_engine();
  std::normal_distribution<double> normal;
  const int n = 4;
  const double k = 2.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Gaussian g = random_gaussian(n, rng);
    const Eigen::VectorXd u = random_unit(n, rng);
    const double spread = std::sqrt(u.dot(g.cov * u));
    const double d = u.dot(g.mean) + 0.8 * k * spread * std::tanh(normal(rng));
    const GaussianSlice slice = slice_gaussian(g, Hyperplane{u, d});
    const double k2 = slice.section_sigma(k);
    ASSERT_GT(k2, 0) << "the cut passes within the ellipsoid";
    const GaussianFrame frame = principal_frame(slice.conditional);
    const Eigen::MatrixXd inverse = g.cov.inverse();
    for (int p = 0; p < 10; ++p) {
      const Eigen::VectorXd w = random_unit(n - 1, rng);
      const Eigen::VectorXd x =
          slice.origin +
          slice.basis * (frame.mean + frame.axes * (k2 * frame.axis_lengths).cwiseProduct(w));
      EXPECT_NEAR(u.dot(x), d, kTolerance);
      EXPECT_NEAR((x - g.mean).dot(inverse * (x - g.mean)), k * k, 1e-10);  // Σ⁻¹'s rounding
    }
  }
}

TEST(GaussianSlice, AHyperplaneBeyondTheEllipsoidMissesIt) {
  Gaussian g{Eigen::VectorXd::Zero(3), Eigen::Vector3d(4, 1, 1).asDiagonal()};
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(slice_gaussian(g, {x, 1.0}).section_sigma(1.0), std::sqrt(0.75), 1e-15);
  EXPECT_LT(slice_gaussian(g, {x, 2.5}).section_sigma(1.0), 0);  // beyond σ = 2 along x
  EXPECT_GT(slice_gaussian(g, {x, 2.5}).section_sigma(2.0), 0);
}

}  // namespace
}  // namespace ndr
