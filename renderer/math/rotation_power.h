#pragma once
// RotationPower: R^x for a rotation R in SO(n) and any real x (paper §2, eqs. 1-12).
//
// R is decomposed once into its real Schur form  R = R'' · R'(θ) · R''ᵀ  (eqs. 9-12), where
// R'(θ) = blockdiag(R₂(θ₁), …, R₂(θ_m), [1]) rotates m mutually orthogonal planes and R'' is an
// orthonormal basis of those planes. Then  R^x = R'' · R'(xθ) · R''ᵀ  (eq. 8): every power is
// a linear interpolation of the angle vector θ, computed with real arithmetic only.
//
// Half-turns (eigenvalue −1, θ = π) are collected and paired into planes by the documented rule
// in rotation_power.cpp; see the README's Maths section.

#include <ndrender/math/rotation_check.h>

#include <Eigen/Dense>

namespace ndr {

// How RotationPower finds the planes of R. Both give the same R^x (to rounding) and the same
// half-turn planes; the order and in-plane bases of the generic planes may differ.
enum class RotationDecomposition {
  // The symmetric part S = (R + Rᵀ)/2 has eigenvalues cos θⱼ and R's planes as eigenspaces:
  // a symmetric eigensolver (several times faster than RealSchur), then a small real Schur form
  // on each group of S's eigenvectors that R couples (rotation_power.cpp says why that is exact).
  kSymmetricEigen,
  // Eigen's RealSchur of R itself (eqs. 9-12 as the paper computes them): the reference.
  kRealSchur,
};

class RotationPower {
 public:
  // Decomposes r. Throws RotationError (see rotation_check.h) if r is not in SO(n) within
  // `tolerance`.
  explicit RotationPower(const Eigen::MatrixXd& r, const RotationTolerance& tolerance = {},
                         RotationDecomposition method = RotationDecomposition::kSymmetricEigen);
  // The same, with `where` naming the input in the RotationError (a file, a JSON pointer), so that
  // a caller with a location does not check r once itself and once more here.
  RotationPower(const Eigen::MatrixXd& r, const RotationTolerance& tolerance,
                const SourceLocation& where,
                RotationDecomposition method = RotationDecomposition::kSymmetricEigen);

  int dim() const;

  // R^x (eq. 8). x = 0 gives I, x = 1 gives R; other x interpolate or extrapolate.
  Eigen::MatrixXd power(double x) const;

  // R^x · points, with points as columns, without forming the n×n matrix when that is cheaper.
  // Requires points.rows() == n (a debug check).
  Eigen::MatrixXd apply_power(double x, const Eigen::MatrixXd& points) const;

  // The principal logarithm: the skew-symmetric L with exp(L) = R and R^x = exp(xL).
  Eigen::MatrixXd log() const;

  // R'' (n×n, orthonormal) and θ (m angles in (−π, π]); plane j is spanned by columns 2j, 2j+1.
  const Eigen::MatrixXd& basis() const;
  const Eigen::VectorXd& angles() const;

  // --- Extras beyond the contract ---

  // m = ⌊n/2⌋ planes. The first rotating_planes() of them have θ ≠ 0 (generic planes first, then
  // the half-turns, which have θ = π exactly); the rest, and the last column when n is odd, are
  // fixed by R.
  int rotating_planes() const { return rotating_planes_; }

  // D(x) = R''_a · (R'_a(xθ) − I), n × 2p, over the p rotating planes, so that
  //   R^x = I + D(x) · R''_aᵀ   and   R^x · A = A + D(x) · (R''_aᵀ A).
  // The form I + low-rank is exact at x = 0 and keeps small angles accurate (cos − 1 is computed
  // as −2 sin²(xθ/2)). PosePath uses it with R''_aᵀ R_a precomputed: one product per frame.
  Eigen::MatrixXd rotated_basis_delta(double x) const;
  // R''_a: the first 2p columns of basis(), and R''_aᵀ stored as its own matrix (a product with a
  // plain matrix is about 20% faster at n = 1024 than with a transposed view).
  auto rotating_basis() const { return basis_.leftCols(2 * rotating_planes_); }
  const Eigen::MatrixXd& rotating_basis_transposed() const { return rotating_basis_t_; }

  // Numerical thresholds of the decomposition (documented in rotation_power.cpp).
  // A 2×2 Schur block with π − |θ| below this is a half-turn (its angle noise is ~n·1e-16).
  static constexpr double kHalfTurnAngle = 1e-9;
  // The canonical half-turn basis skips a projected unit vector whose residual is below this.
  static constexpr double kHalfTurnResidual = 1e-6;
  // kSymmetricEigen: two eigenvectors of S whose coupling |vᵢᵀ R vⱼ| exceeds this times n·ε are
  // decomposed together (a coupling below it is rounding of the eigensolver and the product).
  static constexpr double kCouplingUlps = 64.0;

 private:
  int n_ = 0;
  int rotating_planes_ = 0;
  Eigen::MatrixXd basis_;
  Eigen::VectorXd angles_;
  Eigen::MatrixXd rotating_basis_t_;  // R''_aᵀ, 2p × n
};

// exp of a skew-symmetric matrix (the inverse of RotationPower::log), through the real Schur form
// of the skew matrix. Requires a square, non-empty matrix (a debug check); throws InputError if
// `skew` is not finite or not skew-symmetric to 1e-9·‖skew‖.
Eigen::MatrixXd rotation_exp(const Eigen::MatrixXd& skew);

// The canonical orthonormal basis of a subspace W (given by any orthonormal basis, as columns):
// Gram-Schmidt on the projections of e₁, e₂, … onto W, in that order, skipping any whose residual
// is below RotationPower::kHalfTurnResidual. The result depends only on W, not on the basis
// given. Used for the half-turn rule; exposed so that tests can check it directly.
Eigen::MatrixXd canonical_subspace_basis(const Eigen::MatrixXd& w);

}  // namespace ndr
