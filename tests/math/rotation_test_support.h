#pragma once
// Shared helpers of the rotation tests: a seeded random source (seed printed, taken from
// NDRENDER_TEST_SEED when set), random rotations, rotations with prescribed plane angles, and the
// sizes that keep the suite fast under the sanitizers.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace ndr::rotation_testing {

inline constexpr double kPi = std::numbers::pi;

// True in the ASan/UBSan build of the suite, where the largest sizes are scaled down.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

inline std::uint64_t test_seed() {
  const char* env = std::getenv("NDRENDER_TEST_SEED");
  return env ? std::strtoull(env, nullptr, 10) : 20240611u;
}

// A random engine for the current test: the seed (printed) mixed with the test's name, so tests do
// not share streams. Rerun a failure with NDRENDER_TEST_SEED=<printed seed>.
inline std::mt19937_64 seeded_engine() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::uint64_t seed = test_seed();
  const std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  std::printf("[ seed     ] NDRENDER_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return std::mt19937_64(seed ^ std::hash<std::string>{}(name));
}

// A Haar-random rotation: QR of a Gaussian matrix, signs of R's diagonal fixed, det forced +1.
inline Eigen::MatrixXd random_rotation(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ();
  for (int j = 0; j < n; ++j) {
    if (qr.matrixQR()(j, j) < 0) q.col(j) *= -1.0;
  }
  if (q.determinant() < 0) q.col(0) *= -1.0;
  return q;
}

inline Eigen::Matrix2d plane(double angle) {
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}

// blockdiag(R₂(angles₀), R₂(angles₁), …, 1, …, 1), n × n: the R′(θ) of eq. 10.
inline Eigen::MatrixXd block_rotation(int n, const std::vector<double>& angles) {
  if (2 * static_cast<int>(angles.size()) > n) {
    ADD_FAILURE() << angles.size() << " planes do not fit in " << n << "-D";
    return Eigen::MatrixXd::Identity(n, n);
  }
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n, n);
  for (std::size_t j = 0; j < angles.size(); ++j) {
    r.block<2, 2>(2 * j, 2 * j) = plane(angles[j]);
  }
  return r;
}

// Q·R′(θ)·Qᵀ: a rotation with known planes (columns of Q) and angles (eq. 9).
inline Eigen::MatrixXd rotation_in_basis(const Eigen::MatrixXd& q,
                                         const std::vector<double>& angles) {
  return q * block_rotation(static_cast<int>(q.rows()), angles) * q.transpose();
}

inline double max_abs_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// max|RᵀR − I|: for a square R its orthogonality, for n × d its columns' orthonormality.
inline double orthogonality_residual(const Eigen::MatrixXd& r) {
  return max_abs_diff(r.transpose() * r, Eigen::MatrixXd::Identity(r.cols(), r.cols()));
}

}  // namespace ndr::rotation_testing
