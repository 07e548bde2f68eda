#pragma once
// Shared helpers of the Gaussian tests: a seeded random source (seed printed, taken from
// NDRENDER_TEST_SEED when set) and random Gaussians with well separated eigenvalues.

#include <gtest/gtest.h>
#include <ndrender/math/gaussian.h>

#include <Eigen/Dense>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

namespace ndr::testing {

// The seed of this test program's random Gaussians: NDRENDER_TEST_SEED if set, else fixed.
inline std::uint64_t gaussian_test_seed() {
  const char* env = std::getenv("NDRENDER_TEST_SEED");
  return env ? std::strtoull(env, nullptr, 10) : 20240611u;
}

// A random engine seeded for the current test (seed + hash of the test's name, so tests do not
// share streams); records the seed in the test's output.
inline std::mt19937_64 seeded_engine() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::uint64_t seed = gaussian_test_seed();
  const std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  ::testing::Test::RecordProperty("seed", std::to_string(seed));
  std::printf("[ seed     ] NDRENDER_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return std::mt19937_64(seed ^ std::hash<std::string>{}(name));
}

// A uniformly random rotation (QR of a Gaussian matrix with the signs of R's diagonal fixed).
inline Eigen::MatrixXd random_rotation(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ();
  const Eigen::MatrixXd r = qr.matrixQR().triangularView<Eigen::Upper>();
  for (int j = 0; j < n; ++j) {
    if (r(j, j) < 0) q.col(j) *= -1.0;
  }
  if (q.determinant() < 0) q.col(0) *= -1.0;
  return q;
}

// A Gaussian with random axes and eigenvalues spread over [lo, hi], consecutive ones at least
// (hi − lo)/(2n) apart, so the eigenvectors are well conditioned.
inline Gaussian random_gaussian(int n, std::mt19937_64& rng, double lo = 0.5, double hi = 3.0) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  Eigen::VectorXd lambda(n);
  const double step = (hi - lo) / n;
  for (int i = 0; i < n; ++i) lambda(i) = lo + step * (i + 0.25 + 0.5 * unit(rng));
  const Eigen::MatrixXd q = random_rotation(n, rng);
  Gaussian g;
  g.mean = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
  g.cov = symmetrized(q * lambda.asDiagonal() * q.transpose());
  return g;
}

inline double max_abs_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Rotation by angle a in the plane of axes i, j of n-D space.
inline Eigen::MatrixXd plane_rotation(int n, int i, int j, double a) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n, n);
  r(i, i) = std::cos(a);
  r(j, j) = std::cos(a);
  r(i, j) = -std::sin(a);
  r(j, i) = std::sin(a);
  return r;
}

}  // namespace ndr::testing
