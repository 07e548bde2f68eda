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
//
// IMPLEMENTATION OWNER: rotation-core work (issue 2). Signatures here are a contract that the
// Gaussian, scene and render code build on.

#include <Eigen/Dense>

#include "math/rotation_check.h"

namespace ndr {

class RotationPower {
 public:
  // Decomposes r. Throws RotationError (see rotation_check.h) if r is not in SO(n) within
  // `tolerance`.
  explicit RotationPower(const Eigen::MatrixXd& r, const RotationTolerance& tolerance = {});

  int dim() const;

  // R^x (eq. 8). x = 0 gives I, x = 1 gives R; other x interpolate or extrapolate.
  Eigen::MatrixXd power(double x) const;

  // R^x · points, with points as columns, without forming the n×n matrix when that is cheaper.
  Eigen::MatrixXd apply_power(double x, const Eigen::MatrixXd& points) const;

  // The principal logarithm: the skew-symmetric L with exp(L) = R and R^x = exp(xL).
  Eigen::MatrixXd log() const;

  // R'' (n×n, orthonormal) and θ (m angles in (−π, π]); plane j is spanned by columns 2j, 2j+1.
  const Eigen::MatrixXd& basis() const;
  const Eigen::VectorXd& angles() const;
};

// exp of a skew-symmetric matrix (the inverse of RotationPower::log), through the real Schur form
// of the skew matrix. Throws InputError if `skew` is not skew-symmetric to 1e-9·‖skew‖.
Eigen::MatrixXd rotation_exp(const Eigen::MatrixXd& skew);

}  // namespace ndr
