#include <ndrender/core/number_text.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/gaussian.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace ndr {

namespace {

SourceLocation below(const SourceLocation& where, const std::string& suffix) {
  SourceLocation at = where;
  at.json_path += suffix;
  return at;
}

}  // namespace

void check_gaussian(const Gaussian& g, const SourceLocation& where) {
  const Eigen::Index n = g.mean.size();
  if (n == 0)
    throw InputError(below(where, "/mean"), "the mean is empty; expected at least 1 number");
  if (g.cov.rows() != n || g.cov.cols() != n) {
    throw InputError(below(where, "/cov"), "the covariance is " + std::to_string(g.cov.rows()) +
                                               "x" + std::to_string(g.cov.cols()) + "; expected " +
                                               std::to_string(n) + "x" + std::to_string(n) +
                                               " to match the mean's " + std::to_string(n) +
                                               " entries");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(g.mean(i))) {
      throw InputError(below(where, "/mean/" + std::to_string(i)),
                       "is " + number_text(g.mean(i)) + "; expected a finite number");
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!std::isfinite(g.cov(i, j))) {
        throw InputError(below(where, "/cov/" + std::to_string(i) + "/" + std::to_string(j)),
                         "is " + number_text(g.cov(i, j)) + "; expected a finite number");
      }
    }
  }
  const double scale = g.cov.cwiseAbs().maxCoeff();
  // Symmetry to 1e-9 relative: files written with 17 digits are exactly symmetric, and computed
  // covariances carry only rounding asymmetry far below this.
  const double asymmetry = (g.cov - g.cov.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * scale) {
    Eigen::Index i = 0, j = 0;
    (g.cov - g.cov.transpose()).cwiseAbs().maxCoeff(&i, &j);
    throw InputError(below(where, "/cov"),
                     "is not symmetric: entry [" + std::to_string(i) + "][" + std::to_string(j) +
                         "] = " + number_text(g.cov(i, j)) + " but [" + std::to_string(j) + "][" +
                         std::to_string(i) + "] = " + number_text(g.cov(j, i)));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(symmetrized(g.cov), Eigen::EigenvaluesOnly);
  const double lambda_min = eig.eigenvalues()(0);
  const double lambda_max = eig.eigenvalues()(n - 1);
  if (lambda_max <= 0 || lambda_min <= 0) {
    throw InputError(below(where, "/cov"), "is not positive definite (smallest eigenvalue " +
                                               number_text(lambda_min) +
                                               "); a covariance needs all eigenvalues > 0");
  }
  // Numerically singular: below this floor the eigenvalue is indistinguishable from rounding in
  // an eigen-solver, and Σ⁻¹, log Σ and Σ^{-1/2} are noise.
  const double floor =
      kSpdFloor * static_cast<double>(n) * std::numeric_limits<double>::epsilon() * lambda_max;
  if (lambda_min <= floor) {
    throw InputError(below(where, "/cov"), "is numerically singular (eigenvalues from " +
                                               number_text(lambda_min) + " to " +
                                               number_text(lambda_max) +
                                               "); a covariance needs all eigenvalues > 0");
  }
}

GaussianFrame principal_frame(const Gaussian& g) {
  const Eigen::Index n = g.mean.size();
  NDR_DCHECK(g.cov.rows() == n && g.cov.cols() == n);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(symmetrized(g.cov));
  GaussianFrame frame;
  frame.mean = g.mean;
  frame.axes.resize(n, n);
  frame.axis_lengths.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    // Eigen returns ascending eigenvalues; the paper matches axes in descending order.
    const Eigen::Index src = n - 1 - j;
    Eigen::VectorXd e = eig.eigenvectors().col(src);
    Eigen::Index big = 0;
    e.cwiseAbs().maxCoeff(&big);
    if (e(big) < 0) e = -e;
    frame.axes.col(j) = e;
    // Rounding can leave an eigenvalue of a (semi)definite matrix at −1e-17: that is a zero axis.
    frame.axis_lengths(j) = std::sqrt(std::max(eig.eigenvalues()(src), 0.0));
  }
  // det E = −1: negate the shortest axis, which changes neither Σ nor the ellipsoid.
  if (n > 0 && frame.axes.determinant() < 0) frame.axes.col(n - 1) *= -1.0;
  return frame;
}

Eigen::MatrixXd symmetric_function(const Eigen::MatrixXd& s,
                                   const std::function<double(double)>& f) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(s);
  const Eigen::VectorXd fl = eig.eigenvalues().unaryExpr(f);
  return symmetrized(eig.eigenvectors() * fl.asDiagonal() * eig.eigenvectors().transpose());
}

Eigen::MatrixXd symmetrized(const Eigen::MatrixXd& s) { return 0.5 * (s + s.transpose()); }

}  // namespace ndr
