#pragma once
// An independent reference for R^x (test-only): complex diagonalisation (paper eqs. 2-3) instead
// of the real Schur form of renderer/math/rotation_power.cpp.
//
// R is normal, so its complex Schur form R = Q·T·Q* (Eigen::ComplexSchur, complex QR iterations)
// has T diagonal up to rounding: Q is a unitary eigenvector matrix U and diag(T) = D (eq. 2).
// Then R^x = U·D^x·U* with the principal angles φ = arg λ ∈ (−π, π] (eqs. 3, 7), except on the −1
// eigenspace, where the principal angle is ambiguous. There the reference rebuilds the real −1
// eigenspace W from the real and imaginary parts of its complex eigenvectors (an SVD), and applies
// the documented half-turn rule written out afresh: Gram-Schmidt on P_W·e₁, P_W·e₂, … in n-space
// (skipping residuals below 1e-6), planes (w₁, w₂), (w₃, w₄), … each turned by +π·x.

#include <ndrender/math/eigen_decompositions.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace ndr::reference {

// The same thresholds as the documented rule (RotationPower::kHalfTurnAngle, kHalfTurnResidual),
// restated here so that the reference does not read them from the code under test.
inline constexpr double kHalfTurnAngle = 1e-9;
inline constexpr double kHalfTurnResidual = 1e-6;

inline Eigen::MatrixXd rotation_power(const Eigen::MatrixXd& r, double x) {
  using Complex = std::complex<double>;
  const Eigen::Index n = r.rows();
  const Eigen::MatrixXcd rc = r.cast<Complex>();
  Eigen::ComplexSchur<Eigen::MatrixXcd> schur(rc, /*computeU=*/true);
  const Eigen::MatrixXcd& q = schur.matrixU();
  const Eigen::MatrixXcd& t = schur.matrixT();

  Eigen::MatrixXcd generic = Eigen::MatrixXcd::Zero(n, n);  // Σ e^{ixφ}·u·u* off the −1 space
  std::vector<Eigen::Index> minus_one;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double phi = std::arg(t(k, k));
    if (std::numbers::pi - std::abs(phi) < kHalfTurnAngle) {
      minus_one.push_back(k);
      continue;
    }
    generic += std::polar(1.0, x * phi) * q.col(k) * q.col(k).adjoint();
  }
  Eigen::MatrixXd result = generic.real();
  if (minus_one.empty()) return result;

  // W: the real −1 eigenspace, from the real and imaginary parts of its complex eigenvectors.
  const Eigen::Index d = static_cast<Eigen::Index>(minus_one.size());
  Eigen::MatrixXd parts(n, 2 * d);
  for (Eigen::Index k = 0; k < d; ++k) {
    parts.col(2 * k) = q.col(minus_one[k]).real();
    parts.col(2 * k + 1) = q.col(minus_one[k]).imag();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(parts, Eigen::ComputeThinU);
  const Eigen::MatrixXd w = svd.matrixU().leftCols(d);
  const Eigen::MatrixXd projector = w * w.transpose();

  // The canonical basis: Gram-Schmidt on the projections of e₁, e₂, … (n-space, twice).
  std::vector<Eigen::VectorXd> basis;
  for (Eigen::Index i = 0; i < n && static_cast<Eigen::Index>(basis.size()) < d; ++i) {
    Eigen::VectorXd v = projector.col(i);
    for (int pass = 0; pass < 2; ++pass) {
      for (const Eigen::VectorXd& b : basis) v -= b.dot(v) * b;
    }
    if (v.norm() < kHalfTurnResidual) continue;
    basis.push_back(v / v.norm());
  }
  const double c = std::cos(std::numbers::pi * x);
  const double s = std::sin(std::numbers::pi * x);
  for (std::size_t j = 0; j + 1 < basis.size(); j += 2) {
    const Eigen::VectorXd& a = basis[j];
    const Eigen::VectorXd& b = basis[j + 1];
    // Rotation by xπ from a towards b: a ↦ c·a + s·b, b ↦ −s·a + c·b.
    result +=
        c * (a * a.transpose() + b * b.transpose()) + s * (b * a.transpose() - a * b.transpose());
  }
  return result;
}

}  // namespace ndr::reference
