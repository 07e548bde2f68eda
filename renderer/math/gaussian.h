#pragma once
// n-D normal distributions and their interpolation (paper §3, eqs. 16-20; method.md §4).
//
// IMPLEMENTATION OWNER: Gaussian work (issue 2, extended by issue 5).

#include <Eigen/Dense>

namespace ndr {

struct Gaussian {
  Eigen::VectorXd mean;  // μ
  Eigen::MatrixXd cov;   // Σ, symmetric positive definite
};

// The principal frame of a Gaussian: Σ = E Λ Eᵀ with E ∈ SO(n) and the axis lengths √λ
// in descending order. The equal-density hyper-ellipsoid is {μ + E·diag(√λ)·u : |u| = 1}.
struct GaussianFrame {
  Eigen::VectorXd mean;
  Eigen::MatrixXd axes;          // E, columns are unit eigenvectors, det = +1
  Eigen::VectorXd axis_lengths;  // √λ, descending
};

}  // namespace ndr
