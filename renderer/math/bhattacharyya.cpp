#include <ndrender/math/bhattacharyya.h>

#include <cmath>
#include <string>

namespace ndr {

namespace {

// ln det S of a symmetric positive definite S, from its Cholesky factor: 2 Σ ln Lᵢᵢ.
double log_det_spd(const Eigen::LLT<Eigen::MatrixXd>& llt) {
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

}  // namespace

double bhattacharyya_distance(const Gaussian& g0, const Gaussian& g1) {
  check_gaussian(g0, named_input("first Gaussian"));
  check_gaussian(g1, named_input("second Gaussian"));
  if (g0.mean.size() != g1.mean.size()) {
    throw InputError("the two Gaussians have different dimensions (" +
                     std::to_string(g0.mean.size()) + " and " + std::to_string(g1.mean.size()) +
                     ")");
  }
  const Eigen::MatrixXd cov0 = symmetrized(g0.cov);
  const Eigen::MatrixXd cov1 = symmetrized(g1.cov);
  const Eigen::LLT<Eigen::MatrixXd> llt0(cov0);
  const Eigen::LLT<Eigen::MatrixXd> llt1(cov1);
  const Eigen::LLT<Eigen::MatrixXd> llt_mean(0.5 * (cov0 + cov1));
  const Eigen::VectorXd dmu = g1.mean - g0.mean;
  const double mahalanobis = dmu.dot(llt_mean.solve(dmu));
  const double log_ratio = log_det_spd(llt_mean) - 0.5 * (log_det_spd(llt0) + log_det_spd(llt1));
  const double distance = 0.125 * mahalanobis + 0.5 * log_ratio;
  // Entries near the double range (|Σ| ~ 1e308) overflow the sums above; say so instead of
  // returning inf or NaN.
  if (!std::isfinite(distance)) {
    throw InputError("the Bhattacharyya distance overflows double precision (entries too large)");
  }
  return distance;
}

}  // namespace ndr
