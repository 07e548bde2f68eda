// RotationPower: the real Schur decomposition of a rotation and its powers (paper eqs. 7-12).
//
// Decomposition. R = U·T·Uᵀ with U orthogonal and T quasi-triangular: Eigen's RealSchur of R (the
// reference, RotationDecomposition::kRealSchur), or by default a symmetric eigensolver on
// (R + Rᵀ)/2 followed by small real Schur forms (symmetric_eigen_form below, several times
// faster). R is normal, so T is block diagonal up to rounding: 2×2 blocks for the planes with
// complex eigenvalues e^{±iθ}, 1×1 blocks for the real eigenvalues +1 and −1. For a 2×2 block
// [[a, b], [c, d]] the angle is read as θ = atan2((c − b)/2, (a + d)/2): the skew part gives
// sin θ, the trace part cos θ, so the angle is accurate in (−π, π] even when the block is not
// perfectly normalised (eq. 7).
//
// The half-turn rule (eigenvalue −1, θ = π). A half-turn has no unique plane decomposition: any
// orthonormal pairing of its −1 eigenspace W gives the same R, but different R^x. RealSchur may
// return the −1 eigenvalues as separate, non-adjacent 1×1 blocks, may split a plane very close to
// π into two such blocks, or may keep a 2×2 block whose angle reads π or −π up to rounding. So:
//   1. W collects the Schur vectors of every 1×1 block with a negative eigenvalue and of every 2×2
//      block with π − |θ| < kHalfTurnAngle (1e-9). Its dimension is even since det R = +1.
//   2. A canonical orthonormal basis w₁ … w₂ₖ of W, which depends only on W: Gram-Schmidt on the
//      projections of e₁, e₂, …, eₙ onto W, in that order, skipping any whose residual (after
//      removing the earlier w's) has norm below kHalfTurnResidual (1e-6). Each wⱼ has a positive
//      component along the eᵢ it came from.
//   3. The half-turn planes are (w₁, w₂), (w₃, w₄), …, each a rotation by θ = +π from w₂ⱼ₋₁
//      towards w₂ⱼ (the upper end of (−π, π], as the paper prescribes).
// A plane within 1e-9 of π is thus treated as an exact half-turn (an error below 1e-9·|x|).
//
// The other planes keep their Schur basis and angle; the +1 eigenvectors are paired into planes of
// angle 0 (any pairing: R^x does not depend on it), and when n is odd the last one is the fixed
// axis. Planes are ordered: generic planes (Schur order), half-turns, fixed planes. If the basis
// comes out with det = −1, the sign of a fixed vector is flipped, or else the second vector of a
// generic plane (negating its angle), so that R'' is a rotation; only when every plane is a
// half-turn and n is even is R'' left with det −1, since flipping would change R^x.
//
// Powers (eq. 8). R^x = R''·R'(xθ)·R''ᵀ = I + R''_a·(R'_a(xθ) − I)·R''_aᵀ over the rotating planes
// a. R''_a·(R'_a(xθ) − I) is formed column pair by column pair in O(n²), so a frame costs one
// n×2p×n matrix product (p ≤ n/2 rotating planes): one n×n GEMM for a generic rotation.
#include <ndrender/math/dense_kernels.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/rotation_power.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace ndr {
namespace {

constexpr double kPi = std::numbers::pi;
// kSymmetricEigen: a cluster of more than max(this, n/2) eigenvectors goes to RealSchur of R.
constexpr Eigen::Index kLargestCluster = 64;

struct Plane {
  Eigen::Index col0;
  Eigen::Index col1;
  double angle;
};

// Writes the two delta columns of one plane (b0, b1): [b0 b1]·(R₂(φ) − I).
// cos φ − 1 = −2 sin²(φ/2) avoids cancellation for small φ.
template <typename Out, typename In>
void write_delta_pair(Out&& out0, Out&& out1, const In& b0, const In& b1, double phi) {
  const double h = std::sin(0.5 * phi);
  const double cm1 = -2.0 * h * h;
  const double s = std::sin(phi);
  out0 = cm1 * b0 + s * b1;
  out1 = -s * b0 + cm1 * b1;
}

}  // namespace

Eigen::MatrixXd canonical_subspace_basis(const Eigen::MatrixXd& w) {
  const Eigen::Index n = w.rows();
  const Eigen::Index d = w.cols();
  // Work in W's coordinates: the projection of eᵢ onto W is w·cᵢ with cᵢ = wᵀeᵢ = row i of w, and
  // inner products are the same in both (w is orthonormal). Gram-Schmidt runs twice per vector
  // ("twice is enough") so that the result is orthonormal to rounding.
  Eigen::MatrixXd q(d, d);
  Eigen::Index found = 0;
  std::vector<bool> used(n, false);
  auto residual_of = [&](Eigen::Index i) {
    Eigen::VectorXd r = w.row(i).transpose();
    for (int pass = 0; pass < 2; ++pass) {
      if (found > 0) r -= q.leftCols(found) * (q.leftCols(found).transpose() * r);
    }
    return r;
  };
  for (Eigen::Index i = 0; i < n && found < d; ++i) {
    Eigen::VectorXd r = residual_of(i);
    const double norm = r.norm();
    // Why skip: a residual this small is rounding (or input noise) on a direction already in the
    // basis; normalising it would give an arbitrary, non-canonical vector.
    if (norm < RotationPower::kHalfTurnResidual) continue;
    q.col(found++) = r / norm;
    used[i] = true;
  }
  // Fallback, practically unreachable: every remaining projection fell below the threshold
  // (possible only when W is nearly orthogonal to many eᵢ at once). Take the largest residuals.
  while (found < d) {
    Eigen::Index best = -1;
    double best_norm = 0;
    Eigen::VectorXd best_r;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (used[i]) continue;
      Eigen::VectorXd r = residual_of(i);
      if (r.norm() > best_norm) {
        best_norm = r.norm();
        best = i;
        best_r = r;
      }
    }
    if (best < 0 || best_norm == 0) break;  // cannot happen for an orthonormal w
    q.col(found++) = best_r / best_norm;
    used[best] = true;
  }
  return w * q.leftCols(found);
}

namespace {

// R = U·T·Uᵀ with U orthogonal and T block diagonal up to rounding (R is normal): 2×2 blocks for
// the planes, 1×1 blocks for the eigenvalues ±1, and an exact 0 below the diagonal between
// consecutive blocks, as RealSchur leaves it.
struct SchurForm {
  Eigen::MatrixXd u;
  Eigen::MatrixXd t;
};

SchurForm real_schur_form(const Eigen::MatrixXd& r) {
  Eigen::RealSchur<Eigen::MatrixXd> schur(r, /*computeU=*/true);
  if (schur.info() != Eigen::Success) {
    throw InputError("the real Schur iteration did not converge for this " +
                     std::to_string(r.rows()) + "x" + std::to_string(r.rows()) + " rotation");
  }
  return {schur.matrixU(), schur.matrixT()};
}

// The groups of indices 0 … n−1 joined by `linked(i, j)`, each sorted, in order of their first
// index (union-find with path halving).
template <typename Linked>
std::vector<std::vector<Eigen::Index>> connected_groups(Eigen::Index n, Linked linked) {
  std::vector<Eigen::Index> parent(n);
  for (Eigen::Index i = 0; i < n; ++i) parent[i] = i;
  auto root = [&](Eigen::Index i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < j; ++i) {
      if (linked(i, j)) {
        const Eigen::Index a = root(i), b = root(j);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::vector<std::vector<Eigen::Index>> groups;
  std::vector<Eigen::Index> group_of(n, -1);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index g = root(i);
    if (group_of[g] < 0) {
      group_of[g] = static_cast<Eigen::Index>(groups.size());
      groups.emplace_back();
    }
    groups[group_of[g]].push_back(i);
  }
  return groups;
}

// The same form through the symmetric part (RotationDecomposition::kSymmetricEigen).
//
// Why it works. R = Q·R′(θ)·Qᵀ gives S = (R + Rᵀ)/2 = Q·blockdiag(cos θⱼ·I₂, …, ±1)·Qᵀ: every
// plane of R is an eigenspace of S, so a symmetric eigensolver (V, orthonormal) finds the planes,
// and E = VᵀRV is block diagonal with R restricted to them. What S cannot tell apart are planes
// with equal cos θ (θ and −θ, repeated angles) and planes closer in cos θ than the solver's
// rounding: there V mixes planes and E couples eigenvectors across them. So the eigenvectors are
// grouped by E itself: i and j share a group when |Eᵢⱼ| or |Eⱼᵢ| exceeds τ = kCouplingUlps·n·ε
// (the rounding of the solver and of the two products), and each group's small block of E gets a
// real Schur form of its own. A coupling below τ that is dropped moves R^x by at most about τ.
// In the worst case (all angles equal) there is one group and this is RealSchur of R plus a
// symmetric solve; in the common case the groups are the planes, of size 2.
//
// Why the groups are clusters of close eigenvalues: E commutes with VᵀSV = Λ up to rounding, so
// (λᵢ − λⱼ)·Eᵢⱼ = O(n·ε) and only eigenvectors with close eigenvalues can couple. Why the test is
// on E and not on the gap λⱼ − λᵢ: the solver mixes eigenvectors δ apart by ~ε/δ, and what that
// costs depends on how differently R acts on them (harmless for θ and θ + δ, about 2 sin θ·ε/δ in
// E for θ and −θ + δ); E measures exactly that, a gap threshold would have to assume the worst.
// Not computeDirect: Eigen has it for fixed-size 2×2 and 3×3 only, with relative eigenvalue
// errors up to 1e-8 documented for 3×3 (and S's eigenvalues are always double).
SchurForm symmetric_eigen_form(const Eigen::MatrixXd& r) {
  const Eigen::Index n = r.rows();
  const Eigen::MatrixXd s = 0.5 * (r + r.transpose());
  Eigen::MatrixXd v(n, n), rv(n, n), e(n, n);
  if (const DenseKernels* k = n >= kDenseKernelMinSize ? dense_kernels() : nullptr) {
    Eigen::VectorXd values(n);
    if (!k->symmetric_eigen(s.data(), n, values.data(), v.data())) return real_schur_form(r);
    k->product(r.data(), false, v.data(), false, rv.data(), n, n, n);
    k->product(v.data(), true, rv.data(), false, e.data(), n, n, n);
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(s);
    if (eigen.info() != Eigen::Success) return real_schur_form(r);
    v = eigen.eigenvectors();
    rv.noalias() = r * v;
    e.noalias() = v.transpose() * rv;
  }

  const double tau = RotationPower::kCouplingUlps * static_cast<double>(n) *
                     std::numeric_limits<double>::epsilon();
  const auto groups = connected_groups(n, [&](Eigen::Index i, Eigen::Index j) {
    return std::abs(e(i, j)) > tau || std::abs(e(j, i)) > tau;
  });

  // Why hand a huge cluster to the reference: the Schur form of a k×k block costs like RealSchur of
  // R itself when k is near n, and measured 5× more than RealSchur of R for an isoclinic rotation
  // at n = 256 (bench_rotation's isoclinic rows; many equal eigenvalues make the Francis iteration
  // on the block converge slowly). Below 64 either way takes well under a millisecond.
  std::size_t largest = 0;
  for (const std::vector<Eigen::Index>& g : groups) largest = std::max(largest, g.size());
  if (largest > static_cast<std::size_t>(std::max<Eigen::Index>(kLargestCluster, n / 2))) {
    return real_schur_form(r);
  }

  SchurForm form{Eigen::MatrixXd(n, n), Eigen::MatrixXd::Zero(n, n)};
  Eigen::Index at = 0;
  for (const std::vector<Eigen::Index>& g : groups) {
    const auto k = static_cast<Eigen::Index>(g.size());
    if (k == 1) {  // an eigenvector R keeps: eigenvalue ±1
      form.u.col(at) = v.col(g[0]);
      form.t(at, at) = e(g[0], g[0]);
    } else {
      const Eigen::MatrixXd block = e(g, g);
      Eigen::RealSchur<Eigen::MatrixXd> schur(block, /*computeU=*/true);
      if (schur.info() != Eigen::Success) return real_schur_form(r);
      form.u.middleCols(at, k).noalias() = v(Eigen::all, g) * schur.matrixU();
      form.t.block(at, at, k, k) = schur.matrixT();
    }
    at += k;
  }
  return form;
}

}  // namespace

RotationPower::RotationPower(const Eigen::MatrixXd& r, const RotationTolerance& tolerance,
                             RotationDecomposition method)
    : RotationPower(r, tolerance, SourceLocation{}, method) {}

RotationPower::RotationPower(const Eigen::MatrixXd& r, const RotationTolerance& tolerance,
                             const SourceLocation& where, RotationDecomposition method) {
  check_rotation(r, tolerance, where);
  n_ = static_cast<int>(r.rows());
  const Eigen::Index n = n_;
  basis_.resize(n, n);
  angles_ = Eigen::VectorXd::Zero(n / 2);

  const SchurForm schur = method == RotationDecomposition::kSymmetricEigen ? symmetric_eigen_form(r)
                                                                           : real_schur_form(r);
  const Eigen::MatrixXd& t = schur.t;
  const Eigen::MatrixXd& u = schur.u;

  std::vector<Plane> generic;
  std::vector<Eigen::Index> half_turn_cols;  // spans W, the −1 eigenspace
  std::vector<Eigen::Index> fixed_cols;      // eigenvalue +1
  for (Eigen::Index i = 0; i < n;) {
    // Both forms leave the subdiagonal entry between blocks exactly 0.
    if (i + 1 < n && t(i + 1, i) != 0.0) {
      const double a = t(i, i), b = t(i, i + 1), c = t(i + 1, i), d = t(i + 1, i + 1);
      const double theta = std::atan2(0.5 * (c - b), 0.5 * (a + d));  // eq. 7, in (−π, π]
      if (kPi - std::abs(theta) < kHalfTurnAngle) {
        // Why: a half-turn kept as a 2×2 block reads ±π up to rounding, with a direction chosen
        // by the Schur iteration; it joins W to get the canonical +π planes.
        half_turn_cols.push_back(i);
        half_turn_cols.push_back(i + 1);
      } else {
        generic.push_back({i, i + 1, theta});
      }
      i += 2;
    } else {
      // Why the sign test: R is orthogonal, so a real eigenvalue is ±1 up to rounding; a plane near
      // π that RealSchur split into 1×1 blocks gives two eigenvalues near −1, which join W.
      (t(i, i) < 0 ? half_turn_cols : fixed_cols).push_back(i);
      i += 1;
    }
  }
  if (half_turn_cols.size() % 2 != 0) {
    // An odd −1 eigenspace means det = −1; check_rotation has excluded that unless the input sits
    // at the very edge of the orthogonality tolerance.
    throw RotationError(RotationError::Kind::kReflection, SourceLocation{},
                        "the matrix has an odd number of eigenvalues -1: it is a reflection, not "
                        "a rotation (expected det = +1)");
  }

  Eigen::Index col = 0;
  int plane = 0;
  for (const Plane& p : generic) {
    basis_.col(col++) = u.col(p.col0);
    basis_.col(col++) = u.col(p.col1);
    angles_(plane++) = p.angle;
  }
  const int first_half_turn = plane;
  if (!half_turn_cols.empty()) {
    Eigen::MatrixXd w(n, static_cast<Eigen::Index>(half_turn_cols.size()));
    for (std::size_t k = 0; k < half_turn_cols.size(); ++k) w.col(k) = u.col(half_turn_cols[k]);
    const Eigen::MatrixXd canonical = canonical_subspace_basis(w);
    for (Eigen::Index k = 0; k < canonical.cols(); k += 2) {
      basis_.col(col++) = canonical.col(k);
      basis_.col(col++) = canonical.col(k + 1);
      angles_(plane++) = kPi;  // the half-turn rule: +π from w₂ⱼ₋₁ towards w₂ⱼ
    }
  }
  rotating_planes_ = plane;
  for (Eigen::Index k : fixed_cols) basis_.col(col++) = u.col(k);
  NDR_DCHECK(col == n);

  // Make R'' a rotation where that leaves R^x unchanged (see the header comment).
  const DenseKernels* kernels = n >= kDenseKernelMinSize ? dense_kernels() : nullptr;
  if ((kernels ? kernels->determinant(basis_.data(), n) : basis_.partialPivLu().determinant()) <
      0) {
    const bool has_fixed_column = n % 2 == 1 || rotating_planes_ < n / 2;
    if (has_fixed_column) {
      basis_.col(n - 1) *= -1.0;
    } else if (first_half_turn > 0) {
      basis_.col(2 * first_half_turn - 1) *= -1.0;
      angles_(first_half_turn - 1) = -angles_(first_half_turn - 1);
    }
  }
  rotating_basis_t_ = rotating_basis().transpose();
}

int RotationPower::dim() const { return n_; }
const Eigen::MatrixXd& RotationPower::basis() const { return basis_; }
const Eigen::VectorXd& RotationPower::angles() const { return angles_; }

Eigen::MatrixXd RotationPower::rotated_basis_delta(double x) const {
  Eigen::MatrixXd delta(n_, 2 * rotating_planes_);
  for (int j = 0; j < rotating_planes_; ++j) {
    write_delta_pair(delta.col(2 * j), delta.col(2 * j + 1), basis_.col(2 * j),
                     basis_.col(2 * j + 1), x * angles_(j));
  }
  return delta;
}

Eigen::MatrixXd RotationPower::power(double x) const {
  if (rotating_planes_ == 0) return Eigen::MatrixXd::Identity(n_, n_);
  Eigen::MatrixXd result(n_, n_);
  if (const DenseKernels* k = n_ >= kDenseKernelMinSize ? dense_kernels() : nullptr) {
    const Eigen::MatrixXd delta = rotated_basis_delta(x);
    k->product(delta.data(), false, rotating_basis_t_.data(), false, result.data(), n_,
               2 * rotating_planes_, n_);
  } else {
    result.noalias() = rotated_basis_delta(x) * rotating_basis_t_;  // eq. 8: one GEMM
  }
  result.diagonal().array() += 1.0;
  return result;
}

Eigen::MatrixXd RotationPower::apply_power(double x, const Eigen::MatrixXd& points) const {
  NDR_DCHECK(points.rows() == n_);  // the caller's points live in the rotation's space
  Eigen::MatrixXd result = points;
  if (rotating_planes_ == 0 || points.cols() == 0) return result;
  const double two_p = 2.0 * rotating_planes_;
  const double k = static_cast<double>(points.cols());
  // Cost in multiply-adds: through the planes, 2·(2p·n·k); forming R^x first, 2p·n² + n²·k.
  if (2.0 * two_p * n_ * k <= two_p * n_ * n_ + static_cast<double>(n_) * n_ * k) {
    const auto ba = rotating_basis();
    Eigen::MatrixXd y(ba.cols(), points.cols());
    y.noalias() = rotating_basis_t_ * points;  // coordinates in the planes
    Eigen::MatrixXd z(ba.cols(), points.cols());
    for (int j = 0; j < rotating_planes_; ++j) {
      const double phi = x * angles_(j);
      const double h = std::sin(0.5 * phi);
      const double cm1 = -2.0 * h * h;
      const double s = std::sin(phi);
      z.row(2 * j) = cm1 * y.row(2 * j) - s * y.row(2 * j + 1);
      z.row(2 * j + 1) = s * y.row(2 * j) + cm1 * y.row(2 * j + 1);
    }
    result.noalias() += ba * z;
  } else {
    result.noalias() = power(x) * points;
  }
  return result;
}

Eigen::MatrixXd RotationPower::log() const {
  Eigen::MatrixXd result = Eigen::MatrixXd::Zero(n_, n_);
  if (rotating_planes_ == 0) return result;
  const auto ba = rotating_basis();
  // L = R''·blockdiag(θⱼ·[[0, −1], [1, 0]])·R''ᵀ, the generator with exp(xL) = R^x (eqs. 3, 8).
  Eigen::MatrixXd m(n_, ba.cols());
  for (int j = 0; j < rotating_planes_; ++j) {
    m.col(2 * j) = angles_(j) * ba.col(2 * j + 1);
    m.col(2 * j + 1) = -angles_(j) * ba.col(2 * j);
  }
  result.noalias() = m * ba.transpose();
  // Exactly skew-symmetric, not just to rounding.
  const Eigen::MatrixXd skew = 0.5 * (result - result.transpose());
  return skew;
}

Eigen::MatrixXd rotation_exp(const Eigen::MatrixXd& skew) {
  NDR_DCHECK(skew.size() > 0 && skew.rows() == skew.cols());  // callers build it square
  if (!skew.allFinite()) {
    throw InputError("rotation_exp: the matrix has NaN or Inf entries");
  }
  const Eigen::Index n = skew.rows();
  const double scale = skew.cwiseAbs().maxCoeff();
  if (scale == 0.0) return Eigen::MatrixXd::Identity(n, n);
  const double asymmetry = (skew + skew.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * scale) {
    throw InputError("rotation_exp: the matrix is not skew-symmetric (max|S + S^T| = " +
                     std::to_string(asymmetry) + ", relative " + std::to_string(asymmetry / scale) +
                     " > 1e-9)");
  }
  const Eigen::MatrixXd k = 0.5 * (skew - skew.transpose());
  // A skew matrix is normal: its real Schur form is blockdiag(ωⱼ·[[0, −1], [1, 0]], 0, …) up to
  // rounding, and exp rotates plane j by ωⱼ (the inverse of eq. 8's log).
  Eigen::RealSchur<Eigen::MatrixXd> schur(k, /*computeU=*/true);
  if (schur.info() != Eigen::Success) {
    throw InputError("rotation_exp: the real Schur iteration did not converge");
  }
  const Eigen::MatrixXd& t = schur.matrixT();
  const Eigen::MatrixXd& u = schur.matrixU();
  std::vector<Plane> planes;
  for (Eigen::Index i = 0; i < n;) {
    if (i + 1 < n && t(i + 1, i) != 0.0) {
      planes.push_back({i, i + 1, 0.5 * (t(i + 1, i) - t(i, i + 1))});
      i += 2;
    } else {
      i += 1;  // a zero eigenvalue: a fixed direction
    }
  }
  Eigen::MatrixXd result = Eigen::MatrixXd::Identity(n, n);
  if (planes.empty()) return result;
  const Eigen::Index cols = 2 * static_cast<Eigen::Index>(planes.size());
  Eigen::MatrixXd basis(n, cols), delta(n, cols);
  for (std::size_t j = 0; j < planes.size(); ++j) {
    const Eigen::Index c = 2 * static_cast<Eigen::Index>(j);
    basis.col(c) = u.col(planes[j].col0);
    basis.col(c + 1) = u.col(planes[j].col1);
    write_delta_pair(delta.col(c), delta.col(c + 1), basis.col(c), basis.col(c + 1),
                     planes[j].angle);
  }
  result.noalias() += delta * basis.transpose();
  return result;
}

}  // namespace ndr
