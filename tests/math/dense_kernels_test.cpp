// The AVX2 dense kernels (math/dense_kernels.h) against the baseline Eigen code they replace from
// kDenseKernelMinSize on. Skipped where the build or the CPU has no AVX2 and FMA, or
// NDRENDER_SIMD caps the level below avx2. The two differ by rounding only (FMA), so each result
// is checked to a few ulps times the size.
#include <gtest/gtest.h>
#include <ndrender/math/dense_kernels.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/rotation_power.h>

#include <Eigen/Dense>
#include <cstdio>
#include <random>

#include "rotation_test_support.h"

namespace ndr {
namespace {

constexpr double kEps = 2.220446049250313e-16;

TEST(DenseKernels, ProductsMatchEigen) {
  const DenseKernels* k = dense_kernels();
  if (!k) GTEST_SKIP() << "no AVX2 dense kernels in this build or on this CPU";
  const unsigned seed = 1225;
  std::printf("seed %u\n", seed);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index r, Eigen::Index c) {
    return Eigen::MatrixXd(Eigen::MatrixXd::NullaryExpr(r, c, [&] { return normal(rng); }));
  };
  const Eigen::Index m = 150, kk = 131, n = 143;
  for (int t = 0; t < 4; ++t) {
    const bool ta = t & 1, tb = t & 2;
    const Eigen::MatrixXd a = ta ? random(kk, m) : random(m, kk);
    const Eigen::MatrixXd b = tb ? random(n, kk) : random(kk, n);
    const Eigen::MatrixXd oa = ta ? Eigen::MatrixXd(a.transpose()) : a;
    const Eigen::MatrixXd ob = tb ? Eigen::MatrixXd(b.transpose()) : b;
    const Eigen::MatrixXd reference = oa * ob;
    Eigen::MatrixXd c(m, n);
    k->product(a.data(), ta, b.data(), tb, c.data(), m, kk, n);
    // Each entry sums kk products of N(0, 1) numbers: rounding of the order of kk·ε·|terms|.
    EXPECT_LT((c - reference).cwiseAbs().maxCoeff(), 1e3 * kk * kEps) << "case " << t;
  }
}

TEST(DenseKernels, SymmetricEigenAndDeterminantMatchEigen) {
  const DenseKernels* k = dense_kernels();
  if (!k) GTEST_SKIP() << "no AVX2 dense kernels in this build or on this CPU";
  auto rng = rotation_testing::seeded_engine();
  const Eigen::Index n = 160;
  const Eigen::MatrixXd r = rotation_testing::random_rotation(static_cast<int>(n), rng);
  const Eigen::MatrixXd s = 0.5 * (r + r.transpose());
  Eigen::VectorXd values(n);
  Eigen::MatrixXd vectors(n, n);
  ASSERT_TRUE(k->symmetric_eigen(s.data(), n, values.data(), vectors.data()));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> reference(s);
  // Eigenvalues of a matrix of norm ≤ 1 to n·ε; the vectors as a decomposition of S (a vector of
  // a close pair of eigenvalues is not unique, so they are not compared one by one).
  EXPECT_LT((values - reference.eigenvalues()).cwiseAbs().maxCoeff(), 64 * n * kEps);
  EXPECT_LT((s * vectors - vectors * values.asDiagonal()).cwiseAbs().maxCoeff(), 64 * n * kEps);
  EXPECT_LT((vectors.transpose() * vectors - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(),
            64 * n * kEps);
  // det R = 1; with one column negated, −1.
  EXPECT_NEAR(k->determinant(r.data(), n), 1.0, 1e-10);
  Eigen::MatrixXd flipped = r;
  flipped.col(3) *= -1.0;
  EXPECT_NEAR(k->determinant(flipped.data(), n), -1.0, 1e-10);
}

TEST(DenseKernels, RotationPowerFromTheMinimumSizeOnIsAccurate) {
  // RotationPower takes the kernels from kDenseKernelMinSize on: R^x there against the reference
  // decomposition (Eigen's RealSchur, baseline code), and R^½·R^½ = R.
  auto rng = rotation_testing::seeded_engine();
  const int n = static_cast<int>(kDenseKernelMinSize) + 3;
  const Eigen::MatrixXd r = rotation_testing::random_rotation(n, rng);
  const RotationPower fast(r);
  const RotationPower reference(r, {}, RotationDecomposition::kRealSchur);
  EXPECT_LT((fast.power(0.3) - reference.power(0.3)).cwiseAbs().maxCoeff(), 1e-10);
  const Eigen::MatrixXd half = fast.power(0.5);
  EXPECT_LT((half * half - r).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace ndr
