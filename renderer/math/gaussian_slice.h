#pragma once
// slice_gaussian: the section of an n-D Gaussian's equal-density ellipsoid by a hyperplane,
// exactly, by conditioning on the hyperplane (the Schur complement; maths notes §13).
//
// H = {x : u·x = d}, |u| = 1, with B = orthonormal_complement(u) (n × (n−1)), so that every point
// of H is x = d·u + B·y. In the coordinates z = (y, s) = (Bᵀx, u·x) the Gaussian N(μ, Σ) has
//   μ_y = Bᵀμ,  μ_s = u·μ,  Σ_yy = BᵀΣB,  Σ_ys = BᵀΣu,  σ_ss = uᵀΣu,
// and its quadratic form splits (the block inverse through the Schur complement of σ_ss):
//   (x − μ)ᵀΣ⁻¹(x − μ) = (y − μ_c)ᵀ Σ_c⁻¹ (y − μ_c) + (s − μ_s)² / σ_ss,
//   μ_c = μ_y + Σ_ys·(d − μ_s)/σ_ss,    Σ_c = Σ_yy − Σ_ys Σ_ysᵀ / σ_ss,
// which are the mean and covariance of y given s = d. So the ellipsoid at k standard deviations
// meets H in the (n−1)-D ellipsoid of N(μ_c, Σ_c) at k′ standard deviations,
//   k′² = k² − (d − μ_s)²/σ_ss,
// and misses H when k′² < 0. In n-D the conditional mean is d·u + B·μ_c = μ + Σu·(d − μ_s)/σ_ss
// and the conditional covariance B Σ_c Bᵀ = Σ − Σu uᵀΣ/σ_ss (the tests compare both forms).

#include <ndrender/math/gaussian.h>
#include <ndrender/math/hyperplane_path.h>

#include <Eigen/Dense>
#include <cmath>

namespace ndr {

struct GaussianSlice {
  Eigen::VectorXd origin;  // d·u: where y = 0 lies in n-D
  Eigen::MatrixXd basis;   // B, n × (n−1)
  Gaussian conditional;    // N(μ_c, Σ_c), (n−1)-D, in the coordinates y
  double level_drop = 0;   // (d − μ_s)²/σ_ss: k′² = k² − level_drop

  // k′ for the ellipsoid at k standard deviations, or −1 when H misses it.
  double section_sigma(double k) const {
    const double k2 = k * k - level_drop;
    return k2 > 0 ? std::sqrt(k2) : -1;
  }
};

// Σ must be symmetric positive definite (σ_ss > 0 then); n ≥ 2.
GaussianSlice slice_gaussian(const Gaussian& g, const Hyperplane& h);

}  // namespace ndr
