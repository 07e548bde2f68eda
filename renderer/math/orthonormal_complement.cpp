#include <ndrender/math/orthonormal_complement.h>

namespace ndr {

Eigen::MatrixXd orthonormal_complement(const Eigen::VectorXd& u, bool rotation) {
  const Eigen::Index n = u.size();
  Eigen::MatrixXd basis(n, n);  // u first, then the complement's vectors as they are found
  basis.col(0) = u;
  Eigen::Index found = 1;
  for (Eigen::Index i = 0; i < n && found < n; ++i) {
    Eigen::VectorXd v = Eigen::VectorXd::Unit(n, i);
    for (int pass = 0; pass < 2; ++pass)
      for (Eigen::Index k = 0; k < found; ++k) v -= basis.col(k).dot(v) * basis.col(k);
    const double norm = v.norm();
    if (norm < 1e-6) continue;  // e_i is (to rounding) in the span already taken
    basis.col(found++) = v / norm;
  }
  Eigen::MatrixXd b = basis.rightCols(n - 1);
  if (rotation && n > 1) {
    Eigen::MatrixXd full(n, n);
    full << b, u;
    if (full.determinant() < 0) b.col(n - 2) = -b.col(n - 2);
  }
  return b;
}

}  // namespace ndr
