// PlaneGeodesic: principal angles and the spin-free plane path (plane_geodesic.h).
#include <ndrender/core/error.h>
#include <ndrender/math/plane_geodesic.h>

#include <cmath>

namespace ndr {
namespace {

// Below this the two planes share the direction: its angle is 0 and it does not move.
constexpr double kZeroAngle = 1e-12;

}  // namespace

PlaneGeodesic::PlaneGeodesic(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to) {
  NDR_DCHECK(from.rows() == to.rows() && from.cols() == to.cols() && from.cols() >= 1);
  const Eigen::Index d = from.cols();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(from.transpose() * to,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  u_ = svd.matrixU();
  ga_ = from * u_;
  const Eigen::MatrixXd gz = to * svd.matrixV();
  // W = (I − Fa Faᵀ)·Gz, projected twice so that rounding leaves no component along Fa.
  Eigen::MatrixXd w = gz - from * (from.transpose() * gz);
  w -= from * (from.transpose() * w);
  angles_.resize(d);
  gperp_ = Eigen::MatrixXd::Zero(from.rows(), d);
  for (Eigen::Index i = 0; i < d; ++i) {
    const double s = w.col(i).norm();
    const double c = ga_.col(i).dot(gz.col(i));
    const double tau = std::atan2(s, c);
    if (tau < kZeroAngle) {
      angles_(i) = 0;
      continue;
    }
    // Orthogonal to the directions before it (exactly so in exact arithmetic), then unit.
    Eigen::VectorXd v = w.col(i);
    for (Eigen::Index j = 0; j < i; ++j) v -= gperp_.col(j) * gperp_.col(j).dot(v);
    angles_(i) = tau;
    gperp_.col(i) = v / v.norm();
  }
}

Eigen::MatrixXd PlaneGeodesic::frame(double x) const {
  Eigen::MatrixXd g(ga_.rows(), ga_.cols());
  for (Eigen::Index i = 0; i < ga_.cols(); ++i)
    g.col(i) = std::cos(x * angles_(i)) * ga_.col(i) + std::sin(x * angles_(i)) * gperp_.col(i);
  return g * u_.transpose();
}

RelativeTurn PlaneGeodesic::turn() const {
  Eigen::Index p = 0;
  for (Eigen::Index i = 0; i < angles_.size(); ++i) p += angles_(i) > 0 ? 1 : 0;
  Eigen::MatrixXd basis(ga_.rows(), 2 * p);
  Eigen::VectorXd angles(p);
  for (Eigen::Index i = 0, k = 0; i < angles_.size(); ++i) {
    if (!(angles_(i) > 0)) continue;
    basis.col(2 * k) = ga_.col(i);
    basis.col(2 * k + 1) = gperp_.col(i);
    angles(k++) = angles_(i);
  }
  return RelativeTurn(std::move(basis), std::move(angles));
}

Eigen::VectorXd principal_angles(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return PlaneGeodesic(a, b).angles();
}

}  // namespace ndr
