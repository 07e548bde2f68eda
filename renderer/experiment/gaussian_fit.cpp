#include <ndrender/experiment/gaussian_fit.h>

namespace ndr {

Gaussian fit_gaussian(const Eigen::MatrixXd& samples, const std::string& name) {
  const Eigen::Index n = samples.rows(), d = samples.cols();
  if (n < 2) {
    throw InputError(SourceLocation{name, 0, 0, {}},
                     "has " + std::to_string(n) + " sample; a covariance needs at least 2");
  }
  Gaussian g;
  g.mean = samples.colwise().mean().transpose();
  const Eigen::MatrixXd centred = samples.rowwise() - g.mean.transpose();
  g.cov = symmetrized(centred.transpose() * centred / static_cast<double>(n - 1));
  try {
    check_gaussian(g);
  } catch (const InputError&) {
    // The common cause: N samples span at most N − 1 dimensions.
    const std::string hint =
        n <= d ? "; " + std::to_string(n) + " samples span at most " + std::to_string(n - 1) +
                     " of the " + std::to_string(d) + " dimensions: use --pca K with K < " +
                     std::to_string(n)
               : "; the samples do not vary in every direction: use --pca K to drop the flat ones";
    throw InputError(SourceLocation{name, 0, 0, {}},
                     "the sample covariance of " + std::to_string(n) + " samples in " +
                         std::to_string(d) + " dimensions is singular" + hint);
  }
  return g;
}

}  // namespace ndr
