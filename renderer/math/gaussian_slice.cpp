#include <ndrender/math/gaussian_slice.h>
#include <ndrender/math/orthonormal_complement.h>

#include <cmath>

namespace ndr {

GaussianSlice slice_gaussian(const Gaussian& g, const Hyperplane& h) {
  GaussianSlice out;
  const Eigen::VectorXd& u = h.normal;
  out.origin = h.offset * u;
  out.basis = orthonormal_complement(u);
  const Eigen::MatrixXd& b = out.basis;
  const Eigen::VectorXd sigma_u = g.cov * u;
  const double sigma_ss = u.dot(sigma_u);
  const double delta = h.offset - u.dot(g.mean);
  const Eigen::VectorXd sigma_ys = b.transpose() * sigma_u;
  out.conditional.mean = b.transpose() * g.mean + sigma_ys * (delta / sigma_ss);
  out.conditional.cov = b.transpose() * g.cov * b - sigma_ys * sigma_ys.transpose() / sigma_ss;
  out.conditional.cov = symmetrized(out.conditional.cov);
  out.level_drop = delta * delta / sigma_ss;
  return out;
}

}  // namespace ndr
