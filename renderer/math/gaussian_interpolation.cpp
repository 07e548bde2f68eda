#include <ndrender/core/number_text.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/gaussian_interpolation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace ndr {

namespace {

struct MethodName {
  GaussianMethod method;
  const char* name;   // in files and on the command line
  const char* label;  // in plots and tables, as the README spells it
};

constexpr MethodName kMethodNames[] = {
    {GaussianMethod::kPaper, "paper", "paper (eqs. 16-19)"},
    {GaussianMethod::kLinear, "linear", "linear (eq. 20)"},
    {GaussianMethod::kLogEuclidean, "log-euclidean", "log-Euclidean"},
    {GaussianMethod::kAffineInvariant, "affine-invariant", "affine-invariant"},
    {GaussianMethod::kBuresWasserstein, "bures-wasserstein", "Bures-Wasserstein"},
    {GaussianMethod::kPaperMatched, "paper-matched", "paper, matched axes"},
};

const MethodName& method_name(GaussianMethod method) {
  for (const MethodName& m : kMethodNames) {
    if (m.method == method) return m;
  }
  NDR_DCHECK(false);
  return kMethodNames[0];
}

// +1 for an even permutation, −1 for an odd one (by its cycles: a k-cycle has sign (−1)^(k−1)).
double permutation_sign(const std::vector<int>& perm) {
  std::vector<bool> seen(perm.size(), false);
  double sign = 1;
  for (size_t i = 0; i < perm.size(); ++i) {
    if (seen[i]) continue;
    size_t length = 0;
    for (size_t j = i; !seen[j]; j = static_cast<size_t>(perm[j])) {
      seen[j] = true;
      ++length;
    }
    if (length % 2 == 0) sign = -sign;
  }
  return sign;
}

}  // namespace

EigenMatching match_frames(const GaussianFrame& f0, const GaussianFrame& f1, bool by_assignment) {
  const Eigen::Index n = f0.axes.cols();
  EigenMatching m;
  m.permutation.resize(static_cast<size_t>(n));
  std::iota(m.permutation.begin(), m.permutation.end(), 0);
  // Condition 1 of method.md §4: least change of volume, match by descending eigenvalue.
  if (by_assignment) m.permutation = match_eigenvectors(f0.axes.transpose() * f1.axes);
  Eigen::MatrixXd axes1(n, n);
  Eigen::VectorXd lengths1(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    axes1.col(i) = f1.axes.col(m.permutation[static_cast<size_t>(i)]);
    lengths1(i) = f1.axis_lengths(m.permutation[static_cast<size_t>(i)]);
  }
  // Condition 2: least change of pose, the sign rule; det E₀ = det E₁ = +1, so
  // det(E₁ P E₀ᵀ) = sign(P).
  const Eigen::VectorXd dots = (f0.axes.transpose() * axes1).diagonal();
  m.signs = eigenvector_signs(dots, permutation_sign(m.permutation));
  m.axes0 = f0.axes;
  m.axes1 = axes1 * m.signs.asDiagonal();
  m.lengths0 = f0.axis_lengths;
  m.lengths1 = lengths1;
  return m;
}

namespace {

EigenMatching match_frames(const Gaussian& g0, const Gaussian& g1, bool by_assignment) {
  return match_frames(principal_frame(g0), principal_frame(g1), by_assignment);
}

// x as people write it: 3, -0.5, 1e+300.
}  // namespace

void check_interpolated_gaussian(const Gaussian& g, const std::string& parameter, double value,
                                 const std::string& what, const std::string& hint) {
  const std::string at = parameter + " = " + number_text(value);
  // A far extrapolation (|x| ~ 1e150 and beyond) overflows.
  if (!g.mean.allFinite() || !g.cov.allFinite()) {
    throw InputError(at + ": the interpolated Gaussian overflows double precision");
  }
  const Eigen::Index n = g.cov.rows();
  if (n == 0) return;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(g.cov, Eigen::EigenvaluesOnly);
  const double lambda_min = eig.eigenvalues()(0);
  const double lambda_max = eig.eigenvalues()(n - 1);
  // check_gaussian's rule, so that a result is as valid as an input.
  const double floor =
      kSpdFloor * static_cast<double>(n) * std::numeric_limits<double>::epsilon() * lambda_max;
  if (lambda_min > floor && lambda_max > 0) return;
  const std::string problem =
      lambda_min <= 0
          ? "is not positive definite (smallest eigenvalue " + number_text(lambda_min) + ")"
          : "is numerically singular (eigenvalues from " + number_text(lambda_min) + " to " +
                number_text(lambda_max) + ")";
  throw InputError(at + ": " + what + "'s covariance " + problem + ", so it is no Gaussian; " +
                   hint);
}

GaussianMethod parse_gaussian_method(const std::string& name) {
  for (const MethodName& m : kMethodNames) {
    if (name == m.name) return m.method;
  }
  std::string names;
  for (const MethodName& m : kMethodNames) names += std::string(names.empty() ? "" : ", ") + m.name;
  throw InputError("unknown Gaussian interpolation method '" + name +
                   "'; expected one of: " + names);
}

std::string to_string(GaussianMethod method) { return method_name(method).name; }

std::string display_name(GaussianMethod method) { return method_name(method).label; }

std::vector<std::string> gaussian_method_names() {
  std::vector<std::string> names;
  for (const MethodName& m : kMethodNames) names.emplace_back(m.name);
  return names;
}

std::vector<GaussianMethod> all_gaussian_methods() {
  std::vector<GaussianMethod> methods;
  for (const MethodName& m : kMethodNames) methods.push_back(m.method);
  return methods;
}

bool follows_axes(GaussianMethod method) {
  return method == GaussianMethod::kPaper || method == GaussianMethod::kPaperMatched;
}

Eigen::VectorXd eigenvector_signs(const Eigen::VectorXd& dots, double det_sign) {
  const Eigen::Index n = dots.size();
  // Flip a matched axis when the angle between the pair is more than π/2 (method.md §4; at
  // exactly π/2 either sign turns the axis by π/2, and we keep it).
  Eigen::VectorXd s = dots.unaryExpr([](double d) { return d < 0 ? -1.0 : 1.0; });
  if (n > 0 && det_sign * s.prod() < 0) {
    // A reflection: no rotation maps E₀ onto these axes. Flip back the pair that costs the least
    // in Σ sᵢdᵢ, the one with the smallest |dᵢ| (the last one on a tie: the shortest axes).
    Eigen::Index worst = n - 1;
    for (Eigen::Index i = n - 1; i >= 0; --i) {
      if (std::abs(dots(i)) < std::abs(dots(worst))) worst = i;
    }
    s(worst) = -s(worst);
  }
  return s;
}

std::vector<int> match_eigenvectors(const Eigen::MatrixXd& dots) {
  const int n = static_cast<int>(dots.rows());
  NDR_DCHECK(dots.cols() == n);
  // Hungarian algorithm (shortest augmenting paths with potentials, 1-based with a sentinel
  // column 0) minimising cost(i, j) = −|dᵢⱼ| + kMatchTieBreak·[i ≠ j].
  const double inf = std::numeric_limits<double>::infinity();
  auto cost = [&](int i, int j) {
    return -std::abs(dots(i - 1, j - 1)) + (i == j ? 0.0 : kMatchTieBreak);
  };
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> row_of_col(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    row_of_col[0] = i;
    int j0 = 0;
    std::vector<double> min_v(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      const int i0 = row_of_col[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double reduced = cost(i0, j) - u[i0] - v[j];
        if (reduced < min_v[j]) {
          min_v[j] = reduced;
          way[j] = j0;
        }
        if (min_v[j] < delta) {
          delta = min_v[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[row_of_col[j]] += delta;
          v[j] -= delta;
        } else {
          min_v[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of_col[j0] != 0);
    do {
      const int j1 = way[j0];
      row_of_col[j0] = row_of_col[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> perm(static_cast<size_t>(n));
  for (int j = 1; j <= n; ++j) perm[static_cast<size_t>(row_of_col[j] - 1)] = j - 1;
  return perm;
}

GaussianInterpolation::GaussianInterpolation(const Gaussian& g0, const Gaussian& g1,
                                             GaussianMethod method)
    : method_(method) {
  check_gaussian(g0, named_input("first Gaussian"));
  check_gaussian(g1, named_input("second Gaussian"));
  if (g0.mean.size() != g1.mean.size()) {
    throw InputError("cannot interpolate between Gaussians of different dimensions (" +
                     std::to_string(g0.mean.size()) + " and " + std::to_string(g1.mean.size()) +
                     ")");
  }
  g0_ = {g0.mean, symmetrized(g0.cov)};
  g1_ = {g1.mean, symmetrized(g1.cov)};
  switch (method_) {
    case GaussianMethod::kPaper:
    case GaussianMethod::kPaperMatched: {
      matching_ = match_frames(g0_, g1_, method_ == GaussianMethod::kPaperMatched);
      // R₀→₁ = E₁ E₀ᵀ (eq. 18) with the matched, signed E₁: in SO(n) by construction. Both
      // frames are orthonormal to rounding, so the product passes the rotation check.
      rotation_.emplace(matching_.axes1 * matching_.axes0.transpose());
      break;
    }
    case GaussianMethod::kLinear:
      break;
    case GaussianMethod::kLogEuclidean:
      log0_ = symmetric_function(g0_.cov, [](double l) { return std::log(l); });
      log1_ = symmetric_function(g1_.cov, [](double l) { return std::log(l); });
      break;
    case GaussianMethod::kAffineInvariant: {
      sqrt0_ = symmetric_function(g0_.cov, [](double l) { return std::sqrt(l); });
      const Eigen::MatrixXd inv_sqrt0 =
          symmetric_function(g0_.cov, [](double l) { return 1.0 / std::sqrt(l); });
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
          symmetrized(inv_sqrt0 * g1_.cov * inv_sqrt0));
      m_vectors_ = eig.eigenvectors();
      m_values_ = eig.eigenvalues();
      break;
    }
    case GaussianMethod::kBuresWasserstein: {
      const Eigen::MatrixXd sqrt0 =
          symmetric_function(g0_.cov, [](double l) { return std::sqrt(l); });
      const Eigen::MatrixXd inv_sqrt0 =
          symmetric_function(g0_.cov, [](double l) { return 1.0 / std::sqrt(l); });
      // (Σ₀^½ Σ₁ Σ₀^½)^½: congruent to Σ₁, so positive definite; max(·, 0) only guards rounding.
      const Eigen::MatrixXd middle =
          symmetric_function(symmetrized(sqrt0 * g1_.cov * sqrt0),
                             [](double l) { return std::sqrt(std::max(l, 0.0)); });
      transport_ = symmetrized(inv_sqrt0 * middle * inv_sqrt0);
      break;
    }
  }
}

Eigen::MatrixXd GaussianInterpolation::covariance_at(double x) const {
  switch (method_) {
    case GaussianMethod::kPaper:
    case GaussianMethod::kPaperMatched: {
      // eq. 17: the axis lengths move linearly, λₓ = ((1−x)√λ₀ + x√λ₁)².
      const Eigen::VectorXd lengths = (1 - x) * matching_.lengths0 + x * matching_.lengths1;
      // eq. 18: E_x = R₀→₁(xθ)·E₀; eq. 19: Σ_x = E_x Λ_x E_xᵀ.
      const Eigen::MatrixXd axes = rotation_->apply_power(x, matching_.axes0);
      return symmetrized(axes * lengths.array().square().matrix().asDiagonal() * axes.transpose());
    }
    case GaussianMethod::kLinear:
      return (1 - x) * g0_.cov + x * g1_.cov;  // eq. 20
    case GaussianMethod::kLogEuclidean:
      return symmetric_function((1 - x) * log0_ + x * log1_, [](double l) { return std::exp(l); });
    case GaussianMethod::kAffineInvariant: {
      const Eigen::VectorXd powered = m_values_.unaryExpr([x](double l) { return std::pow(l, x); });
      const Eigen::MatrixXd mx = m_vectors_ * powered.asDiagonal() * m_vectors_.transpose();
      return symmetrized(sqrt0_ * mx * sqrt0_);
    }
    case GaussianMethod::kBuresWasserstein: {
      const Eigen::Index n = g0_.cov.rows();
      const Eigen::MatrixXd a = (1 - x) * Eigen::MatrixXd::Identity(n, n) + x * transport_;
      return symmetrized(a * g0_.cov * a);
    }
  }
  NDR_DCHECK(false);
  return g0_.cov;
}

Gaussian GaussianInterpolation::at(double x) const {
  // eq. 16 for every method.
  Gaussian g{(1 - x) * g0_.mean + x * g1_.mean, covariance_at(x)};
  check_interpolated_gaussian(g, "x", x, "the " + to_string(method_) + " interpolation",
                              "an extrapolation (x outside [0, 1]) can leave the positive definite "
                              "matrices");
  return g;
}

GaussianFrame GaussianInterpolation::frame_at(double x) const {
  if (follows_axes(method_)) {
    GaussianFrame frame;
    frame.mean = (1 - x) * g0_.mean + x * g1_.mean;
    frame.axes = rotation_->apply_power(x, matching_.axes0);
    // Beyond [0, 1] a length can pass through 0 and change sign; the axis length is its size.
    frame.axis_lengths = ((1 - x) * matching_.lengths0 + x * matching_.lengths1).cwiseAbs();
    return frame;
  }
  return principal_frame(at(x));
}

}  // namespace ndr
