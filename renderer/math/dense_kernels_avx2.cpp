// The AVX2 and FMA copy of DenseKernels (dense_kernels.h): built with -mavx2 -mfma, alone (not in
// a unity batch). Eigen's namespace is renamed here, before its first include, so that none of
// the Eigen code compiled in this file has the name of the baseline's (dense_kernels.h says why).
// Nothing else that includes Eigen may be included here.
#define Eigen ndr_eigen_avx2
#include <ndrender/math/dense_kernels.h>

#include <Eigen/Dense>

namespace ndr {
namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;
using ConstMap = Eigen::Map<const Matrix>;

void product(const double* a, bool transpose_a, const double* b, bool transpose_b, double* c,
             long m, long k, long n) {
  const ConstMap ma(a, transpose_a ? k : m, transpose_a ? m : k);
  const ConstMap mb(b, transpose_b ? n : k, transpose_b ? k : n);
  Eigen::Map<Matrix> mc(c, m, n);
  if (transpose_a && transpose_b) {
    mc.noalias() = ma.transpose() * mb.transpose();
  } else if (transpose_a) {
    mc.noalias() = ma.transpose() * mb;
  } else if (transpose_b) {
    mc.noalias() = ma * mb.transpose();
  } else {
    mc.noalias() = ma * mb;
  }
}

bool symmetric_eigen(const double* s, long n, double* values, double* vectors) {
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(ConstMap(s, n, n));
  if (eigen.info() != Eigen::Success) return false;
  Eigen::Map<Eigen::VectorXd>(values, n) = eigen.eigenvalues();
  Eigen::Map<Matrix>(vectors, n, n) = eigen.eigenvectors();
  return true;
}

double determinant(const double* a, long n) {
  return ConstMap(a, n, n).partialPivLu().determinant();
}

}  // namespace

extern const DenseKernels kDenseKernelsAvx2;
const DenseKernels kDenseKernelsAvx2 = {&product, &symmetric_eigen, &determinant};

}  // namespace ndr
