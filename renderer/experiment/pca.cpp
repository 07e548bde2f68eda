#include <ndrender/core/error.h>
#include <ndrender/experiment/pca.h>
#include <ndrender/math/eigen_decompositions.h>

#include <algorithm>
#include <string>

namespace ndr {

void check_pca_components(int components, Eigen::Index samples, Eigen::Index dims) {
  const Eigen::Index limit = std::min<Eigen::Index>(samples - 1, dims);
  if (components < 1 || components > limit) {
    throw InputError("--pca " + std::to_string(components) + ": expected 1 to " +
                     std::to_string(limit) + " components for " + std::to_string(samples) +
                     " samples of dimension " + std::to_string(dims) +
                     " (or 0 to keep the vectors as they are)");
  }
}

Pca::Pca(const Eigen::MatrixXd& samples, int components) {
  const Eigen::Index n = samples.rows();
  check_pca_components(components, n, samples.cols());
  mean_ = samples.colwise().mean().transpose();
  const Eigen::MatrixXd centred = samples.rowwise() - mean_.transpose();
  // SVD of the centred data rather than an eigen-decomposition of its D×D covariance: D can be
  // large (896 pixels) while N is small, and the SVD keeps the small singular values accurate.
  Eigen::BDCSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
  components_ = svd.matrixV().leftCols(components);
  for (Eigen::Index j = 0; j < components; ++j) {
    Eigen::Index big = 0;
    components_.col(j).cwiseAbs().maxCoeff(&big);
    if (components_(big, j) < 0) components_.col(j) *= -1.0;
  }
  variances_ = svd.singularValues().head(components).array().square() / static_cast<double>(n - 1);
}

Eigen::MatrixXd Pca::project(const Eigen::MatrixXd& samples) const {
  return (samples.rowwise() - mean_.transpose()) * components_;
}

}  // namespace ndr
