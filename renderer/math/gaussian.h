#pragma once
// n-D normal distributions N(μ, Σ) and their principal frames (paper §3; method.md §4).
//
// An equal-density surface of N(μ, Σ) is a hyper-ellipsoid with centre μ, axes the eigenvectors
// of Σ and axis lengths ∝ √eigenvalues. Its principal frame writes Σ = E Λ Eᵀ with E ∈ SO(n) and
// λ in descending order; that is what the paper's interpolation (eqs. 16-19) moves.
//
// This file also holds the small toolbox of symmetric-matrix functions (E f(Λ) Eᵀ) that the
// interpolation methods are written in.

#include <ndrender/core/error.h>

#include <Eigen/Dense>
#include <functional>
#include <string>

namespace ndr {

struct Gaussian {
  Eigen::VectorXd mean;  // μ
  Eigen::MatrixXd cov;   // Σ, symmetric positive definite
};

// The principal frame of a Gaussian: Σ = E Λ Eᵀ with E ∈ SO(n) and the axis lengths √λ.
// The equal-density hyper-ellipsoid is {μ + E·diag(√λ)·u : |u| = 1}.
// principal_frame() returns the lengths in descending order; the paper's interpolation path
// (GaussianInterpolation::frame_at) keeps its matched axis order instead, so that the axes move
// continuously, and its lengths may then cross.
struct GaussianFrame {
  Eigen::VectorXd mean;
  Eigen::MatrixXd axes;          // E, columns are unit eigenvectors, det = +1
  Eigen::VectorXd axis_lengths;  // √λ (descending from principal_frame())
};

// Throws InputError at `where` unless g is a valid n-D Gaussian, n ≥ 1: mean of size n, cov n×n,
// every entry finite, cov symmetric (to 1e-9 of its largest entry) and positive definite (its
// smallest eigenvalue above kSpdFloor·n·ε·λ_max, i.e. not numerically singular).
// The message names the JSON path below where.json_path ("/mean/2", "/cov").
void check_gaussian(const Gaussian& g, const SourceLocation& where = {});

// The ratio λ_min / (n·ε·λ_max) below which check_gaussian calls a covariance singular.
inline constexpr double kSpdFloor = 16.0;

// The principal frame of one Gaussian (eigen-decomposition, descending, det E = +1).
// Each eigenvector's largest-magnitude entry is made positive, and if det E = −1 the last column
// (the shortest axis) is negated, so the frame is deterministic. Eigenvalues that rounding made
// slightly negative count as 0. Does not validate beyond sizes; see check_gaussian.
GaussianFrame principal_frame(const Gaussian& g);

// f(S) = E f(Λ) Eᵀ for a symmetric S = E Λ Eᵀ (only the lower triangle of s is read).
Eigen::MatrixXd symmetric_function(const Eigen::MatrixXd& s,
                                   const std::function<double(double)>& f);

// A SourceLocation naming an input that is not a file ("first Gaussian", "key 2").
inline SourceLocation named_input(const std::string& name) {
  SourceLocation where;
  where.file = name;
  return where;
}

// (S + Sᵀ)/2: removes the rounding asymmetry of a product that is symmetric in exact arithmetic.
Eigen::MatrixXd symmetrized(const Eigen::MatrixXd& s);

}  // namespace ndr
