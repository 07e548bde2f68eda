// RelativeTurn: exp(x·L) for a generator with angles of any size (relative_turn.h).
#include <ndrender/core/error.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/relative_turn.h>

#include <cmath>
#include <map>
#include <utility>

namespace ndr {

RelativeTurn::RelativeTurn(int n, const std::vector<TurnPlane>& planes)
    : n_(n), generator_(Eigen::MatrixXd::Zero(n, n)) {
  // Merge the planes: [j, i, θ] is [i, j, −θ], and a plane listed twice adds its angles.
  std::map<std::pair<int, int>, double> merged;
  for (const TurnPlane& p : planes) {
    NDR_DCHECK(p.i >= 0 && p.i < n && p.j >= 0 && p.j < n && p.i != p.j);
    const bool ordered = p.i < p.j;
    merged[ordered ? std::pair{p.i, p.j} : std::pair{p.j, p.i}] += ordered ? p.radians : -p.radians;
  }
  std::vector<int> uses(static_cast<std::size_t>(n), 0);
  bool disjoint = true;
  for (const auto& [plane, angle] : merged) {
    // L_ij e_i = e_j, L_ij e_j = −e_i.
    generator_(plane.second, plane.first) += angle;
    generator_(plane.first, plane.second) -= angle;
    if (angle == 0.0) continue;
    disjoint = disjoint && ++uses[plane.first] == 1 && ++uses[plane.second] == 1;
  }
  if (!disjoint) {
    decompose_by_schur();
    return;
  }
  // Disjoint coordinate planes: B's columns are the unit vectors themselves, exactly.
  std::vector<std::pair<std::pair<int, int>, double>> turning;
  for (const auto& entry : merged)
    if (entry.second != 0.0) turning.push_back(entry);
  const Eigen::Index p = static_cast<Eigen::Index>(turning.size());
  basis_ = Eigen::MatrixXd::Zero(n, 2 * p);
  angles_.resize(p);
  for (Eigen::Index k = 0; k < p; ++k) {
    basis_(turning[k].first.first, 2 * k) = 1;
    basis_(turning[k].first.second, 2 * k + 1) = 1;
    angles_(k) = turning[k].second;
  }
  basis_t_ = basis_.transpose();
}

RelativeTurn::RelativeTurn(const Eigen::MatrixXd& generator)
    : n_(static_cast<int>(generator.rows())), generator_(generator) {
  NDR_DCHECK(generator.rows() == generator.cols() &&
             (generator + generator.transpose()).cwiseAbs().maxCoeff() <=
                 1e-12 * std::max(1.0, generator.cwiseAbs().maxCoeff()));
  generator_ = 0.5 * (generator - generator.transpose());
  decompose_by_schur();
}

RelativeTurn::RelativeTurn(Eigen::MatrixXd basis, Eigen::VectorXd angles)
    : n_(static_cast<int>(basis.rows())), basis_(std::move(basis)), angles_(std::move(angles)) {
  NDR_DCHECK(basis_.cols() == 2 * angles_.size());
  generator_ = Eigen::MatrixXd::Zero(n_, n_);
  for (Eigen::Index k = 0; k < angles_.size(); ++k)
    generator_.noalias() += angles_(k) * (basis_.col(2 * k + 1) * basis_.col(2 * k).transpose() -
                                          basis_.col(2 * k) * basis_.col(2 * k + 1).transpose());
  basis_t_ = basis_.transpose();
}

void RelativeTurn::decompose_by_schur() {
  // A skew matrix is normal, so its real Schur form is block diagonal: blocks ω·[[0, −1], [1, 0]]
  // (plane (u₀, u₁) with L u₀ = ω u₁) and zeros, up to rounding (as in rotation_exp).
  const Eigen::Index n = n_;
  basis_.resize(n, 0);
  angles_.resize(0);
  if (n == 0 || generator_.cwiseAbs().maxCoeff() == 0.0) {
    basis_t_ = basis_.transpose();
    return;
  }
  const Eigen::RealSchur<Eigen::MatrixXd> schur(generator_, /*computeU=*/true);
  NDR_DCHECK(schur.info() == Eigen::Success);  // Schur of a finite normal matrix converges
  const Eigen::MatrixXd& t = schur.matrixT();
  const Eigen::MatrixXd& u = schur.matrixU();
  std::vector<std::pair<Eigen::Index, double>> planes;
  for (Eigen::Index i = 0; i < n;) {
    if (i + 1 < n && t(i + 1, i) != 0.0) {
      planes.push_back({i, 0.5 * (t(i + 1, i) - t(i, i + 1))});
      i += 2;
    } else {
      i += 1;  // a zero eigenvalue: a fixed direction
    }
  }
  const Eigen::Index p = static_cast<Eigen::Index>(planes.size());
  basis_.resize(n, 2 * p);
  angles_.resize(p);
  for (Eigen::Index k = 0; k < p; ++k) {
    basis_.col(2 * k) = u.col(planes[k].first);
    basis_.col(2 * k + 1) = u.col(planes[k].first + 1);
    angles_(k) = planes[k].second;
  }
  basis_t_ = basis_.transpose();
}

double RelativeTurn::largest_angle() const {
  return angles_.size() == 0 ? 0.0 : angles_.cwiseAbs().maxCoeff();
}

Eigen::MatrixXd RelativeTurn::delta(double x) const {
  Eigen::MatrixXd d(n_, basis_.cols());
  for (Eigen::Index k = 0; k < angles_.size(); ++k) {
    // [b₀ b₁]·(R₂(φ) − I), with cos φ − 1 = −2 sin²(φ/2) against cancellation at small φ.
    const double phi = x * angles_(k);
    const double h = std::sin(0.5 * phi);
    const double cm1 = -2.0 * h * h;
    const double s = std::sin(phi);
    d.col(2 * k) = cm1 * basis_.col(2 * k) + s * basis_.col(2 * k + 1);
    d.col(2 * k + 1) = -s * basis_.col(2 * k) + cm1 * basis_.col(2 * k + 1);
  }
  return d;
}

Eigen::MatrixXd RelativeTurn::at(double x) const {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n_, n_);
  if (angles_.size() > 0) r.noalias() += delta(x) * basis_t_;
  return r;
}

}  // namespace ndr
