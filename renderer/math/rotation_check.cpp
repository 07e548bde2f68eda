// Validation of rotation inputs (eq. 1) and the opt-in nearest rotation (polar decomposition).
#include <ndrender/math/dense_kernels.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/rotation_check.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ndr {
namespace {

std::string format_g(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string shape_of(const Eigen::MatrixXd& r) {
  return std::to_string(r.rows()) + "x" + std::to_string(r.cols());
}

// Empty, non-square and non-finite inputs: the checks that come before any arithmetic.
void check_shape_and_finite(const Eigen::MatrixXd& r, const SourceLocation& where) {
  if (r.size() == 0) {
    throw RotationError(RotationError::Kind::kEmpty, where,
                        "the matrix is empty (expected an n x n rotation, n >= 1)");
  }
  if (r.rows() != r.cols()) {
    throw RotationError(RotationError::Kind::kNotSquare, where,
                        "the matrix is " + shape_of(r) +
                            ", not square (a rotation is n x n: n lines of n numbers)");
  }
  for (Eigen::Index j = 0; j < r.cols(); ++j) {
    for (Eigen::Index i = 0; i < r.rows(); ++i) {
      const double v = r(i, j);
      if (!std::isfinite(v)) {
        throw RotationError(RotationError::Kind::kNonFinite, where,
                            "entry (row " + std::to_string(i + 1) + ", column " +
                                std::to_string(j + 1) + ") is " + (std::isnan(v) ? "NaN" : "Inf") +
                                " (a rotation has finite entries)");
      }
    }
  }
}

[[noreturn]] void throw_reflection(const SourceLocation& where, const std::string& what) {
  throw RotationError(
      RotationError::Kind::kReflection, where,
      what + " has det = -1: it is a reflection, not a rotation (expected det = +1)");
}

}  // namespace

void check_rotation(const Eigen::MatrixXd& r, const RotationTolerance& tolerance,
                    const SourceLocation& where) {
  check_shape_and_finite(r, where);
  const Eigen::Index n = r.rows();
  // Eq. 1: RᵀR = I. For a square matrix RᵀR = I implies RRᵀ = I, and the two residuals agree to
  // first order, so one product suffices; RᵀR is symmetric, so only its lower triangle is formed
  // (a rank update, half the multiplications of the full product).
  // From kDenseKernelMinSize on with the AVX2 kernels (dense_kernels.h), the full product.
  const DenseKernels* kernels = n >= kDenseKernelMinSize ? dense_kernels() : nullptr;
  Eigen::MatrixXd gram(n, n);
  if (kernels) {
    kernels->product(r.data(), true, r.data(), false, gram.data(), n, n, n);
  } else {
    gram.setZero();
    gram.selfadjointView<Eigen::Lower>().rankUpdate(r.transpose());
  }
  gram.diagonal().array() -= 1.0;
  double residual = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    residual = std::max(residual, gram.col(j).tail(n - j).cwiseAbs().maxCoeff());
  }
  const double limit = tolerance.orthogonality * static_cast<double>(n);
  if (!(residual <= limit)) {
    throw RotationError(RotationError::Kind::kNotOrthogonal, where,
                        "the matrix is not orthogonal: max|R^T R - I| = " + format_g(residual) +
                            " exceeds the tolerance " + format_g(limit) + " (" +
                            format_g(tolerance.orthogonality) + " * n)",
                        residual);
  }
  // Orthogonal, so det = ±1 up to rounding; the sign decides (eq. 1: det R = +1).
  const double det = kernels ? kernels->determinant(r.data(), n) : r.partialPivLu().determinant();
  if (det < 0) throw_reflection(where, "the matrix");
}

Eigen::MatrixXd nearest_rotation(const Eigen::MatrixXd& r, const SourceLocation& where) {
  check_shape_and_finite(r, where);
  // Polar decomposition r = Q·S with Q = U·Vᵀ from the SVD r = U·Σ·Vᵀ: Q is the orthogonal matrix
  // nearest to r in the Frobenius norm.
  Eigen::MatrixXd q(r.rows(), r.cols());
  if (r.rows() <= 16) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
    q.noalias() = svd.matrixU() * svd.matrixV().transpose();
  } else {
    Eigen::BDCSVD<Eigen::MatrixXd> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
    q.noalias() = svd.matrixU() * svd.matrixV().transpose();
  }
  if (q.partialPivLu().determinant() < 0) throw_reflection(where, "the nearest orthogonal matrix");
  return q;
}

}  // namespace ndr
