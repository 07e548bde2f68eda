#pragma once
// The maximum-likelihood mean and the unbiased sample covariance of a set of samples:
//   μ = (1/N) Σ yᵢ,   Σ = (1/(N − 1)) Σ (yᵢ − μ)(yᵢ − μ)ᵀ.

#include <ndrender/math/gaussian.h>

#include <Eigen/Dense>
#include <string>

namespace ndr {

// `samples` one per row. Throws InputError naming `name` if there are fewer than 2 samples or
// the covariance is not positive definite (e.g. fewer samples than dimensions + 1), with a hint.
Gaussian fit_gaussian(const Eigen::MatrixXd& samples, const std::string& name);

}  // namespace ndr
