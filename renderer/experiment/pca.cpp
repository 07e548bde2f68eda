#include "experiment/pca.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace ndr {

Pca::Pca(const Eigen::MatrixXd& samples, int components) {
  const Eigen::Index n = samples.rows(), d = samples.cols();
  const Eigen::Index limit = std::min<Eigen::Index>(n - 1, d);
  if (components < 1 || components > limit) {
    throw InputError("--pca " + std::to_string(components) + ": expected 1 to " +
                     std::to_string(limit) + " components for " + std::to_string(n) +
                     " samples of dimension " + std::to_string(d) +
                     " (or 0 to keep the vectors as they are)");
  }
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
