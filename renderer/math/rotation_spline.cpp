// RotationSpline: cumulative Catmull-Rom (C¹) and B-spline (C²) curves in SO(n) × ℝⁿ; the maths is
// in rotation_spline.h.
#include <ndrender/math/rotation_spline.h>

#include <algorithm>

namespace ndr {
namespace {

// The relative rotation of two keys may be off SO(n) by the sum of their rounding.
RotationTolerance relative_tolerance() {
  RotationTolerance tolerance;
  tolerance.orthogonality *= 3;
  return tolerance;
}

// The four cubic B-spline basis functions that are non-zero on [k[2], k[3]], for the local knots
// k = τ_{i−2} … τ_{i+3} (Cox-de Boor, as in Piegl and Tiller's algorithm A2.2).
std::array<double, 4> cubic_basis(const std::array<double, 6>& k, double t) {
  std::array<double, 4> n{1, 0, 0, 0};
  std::array<double, 4> left{}, right{};
  for (int j = 1; j <= 3; ++j) {
    left[j] = t - k[3 - j];
    right[j] = k[2 + j] - t;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double temp = n[r] / (right[r + 1] + left[j - r]);
      n[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n[j] = saved;
  }
  return n;
}

// The knots τ_j = t_j, extended by two phantom knots at each end that repeat the end intervals:
// τ_{−2}, τ_{−1} and τ_K, τ_{K+1}.
double extended_knot(const std::vector<double>& times, int j) {
  const int count = static_cast<int>(times.size());
  if (j < 0) return times[0] + j * (times[1] - times[0]);
  if (j >= count) return times[count - 1] + (j - count + 1) * (times[count - 1] - times[count - 2]);
  return times[j];
}

// The local knots τ_{i−2} … τ_{i+3} of segment i.
std::array<double, 6> local_knots(const std::vector<double>& times, int i) {
  std::array<double, 6> k{};
  for (int m = 0; m < 6; ++m) k[m] = extended_knot(times, i - 2 + m);
  return k;
}

// The world-frame velocities at the keys: the non-uniform Catmull-Rom tangents v_i (rotation,
// from the neighbouring keys' logs) and w_i (translation), one-sided at the ends (the reflected
// phantom key of the classic Catmull-Rom).
struct KeyTangents {
  std::vector<Eigen::MatrixXd> rotation;
  std::vector<Eigen::VectorXd> translation;
};

KeyTangents catmull_rom_tangents(const std::vector<double>& times, const std::vector<Pose>& poses) {
  const int count = static_cast<int>(times.size());
  std::vector<Eigen::MatrixXd> logs;  // log(R_{j+1} R_jᵀ)
  for (int j = 0; j + 1 < count; ++j) {
    logs.push_back(
        RotationPower(poses[j + 1].rotation * poses[j].rotation.transpose(), relative_tolerance())
            .log());
  }
  KeyTangents out{std::vector<Eigen::MatrixXd>(count), std::vector<Eigen::VectorXd>(count)};
  for (int i = 0; i < count; ++i) {
    if (i == 0 || i == count - 1) {
      const int j = i == 0 ? 0 : count - 2;
      const double dt = times[j + 1] - times[j];
      out.rotation[i] = logs[j] / dt;
      out.translation[i] = (poses[j + 1].translation - poses[j].translation) / dt;
    } else {
      const double span = times[i + 1] - times[i - 1];
      out.rotation[i] = (logs[i] + logs[i - 1]) / span;
      out.translation[i] = (poses[i + 1].translation - poses[i - 1].translation) / span;
    }
  }
  return out;
}

}  // namespace

RotationSpline::RotationSpline(Kind kind, const std::vector<double>& times,
                               const std::vector<Pose>& poses)
    : kind_(kind), times_(times) {
  NDR_DCHECK(times.size() >= 2 && poses.size() == times.size());
  if (kind_ == Kind::kCatmullRom) {
    build_catmull_rom(poses);
  } else {
    build_bspline(poses);
  }
}

void RotationSpline::build_catmull_rom(const std::vector<Pose>& poses) {
  const KeyTangents v = catmull_rom_tangents(times_, poses);
  for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
    const double dt = times_[i + 1] - times_[i];
    // Bézier control points q₀ = R_i, q₁ = exp(Ω₁)R_i, q₂ = exp(−Ω₃)R_{i+1}, q₃ = R_{i+1}.
    // Ω₁ and Ω₃ have angles below 2π/3 (each log has angles ≤ π and Δ/3 ≤ span/3), so their
    // exponentials' principal logs give them back and powers of them are exp(β·Ω).
    const Eigen::MatrixXd e1 = rotation_exp(v.rotation[i] * (dt / 3));
    const Eigen::MatrixXd e3 = rotation_exp(v.rotation[i + 1] * (dt / 3));
    const Eigen::MatrixXd q1 = e1 * poses[i].rotation;
    const Eigen::MatrixXd q2 = e3.transpose() * poses[i + 1].rotation;
    const int first = static_cast<int>(powers_.size());
    powers_.emplace_back(e1, relative_tolerance());
    powers_.emplace_back(q2 * q1.transpose(), relative_tolerance());
    powers_.emplace_back(e3, relative_tolerance());
    const Eigen::VectorXd c0 = poses[i].translation;
    const Eigen::VectorXd c1 = c0 + v.translation[i] * (dt / 3);
    const Eigen::VectorXd c3 = poses[i + 1].translation;
    const Eigen::VectorXd c2 = c3 - v.translation[i + 1] * (dt / 3);
    Segment s;
    s.base = poses[i].rotation;
    s.base_translation = c0;
    s.factors = {Factor{first, 1.0, c1 - c0}, Factor{first + 1, 1.0, c2 - c1},
                 Factor{first + 2, 1.0, c3 - c2}};
    s.knots[0] = times_[i];
    s.knots[1] = times_[i + 1];
    segments_.push_back(std::move(s));
  }
}

void RotationSpline::build_bspline(const std::vector<Pose>& poses) {
  const int count = static_cast<int>(times_.size());
  // Ω_j = log(R_j R_{j−1}ᵀ) for 1 ≤ j ≤ K−1: powers_[j − 1].
  for (int j = 1; j < count; ++j) {
    powers_.emplace_back(poses[j].rotation * poses[j - 1].rotation.transpose(),
                         relative_tolerance());
  }
  // Phantom control points P_{−1} and P_K on the end geodesics. At t_0 the curve is
  // exp(c·Ω₁)·exp((b + c)·Ω₀)·P_{−1} with (a, b, c) the weights of P_{−1}, P_0, P_1 there; with
  // Ω₀ = (c/a)·Ω₁ this is exactly P_0. Likewise Ω_K = (a′/c′)·Ω_{K−1} ends the curve at P_{K−1}.
  const std::array<double, 4> start = cubic_basis(local_knots(times_, 0), times_[0]);
  const std::array<double, 4> end = cubic_basis(local_knots(times_, count - 2), times_[count - 1]);
  const double start_scale = start[2] / start[0];
  const double end_scale = end[1] / end[3];
  auto omega = [&](int j) -> std::pair<int, double> {
    if (j == 0) return {0, start_scale};
    if (j == count) return {count - 2, end_scale};
    return {j - 1, 1.0};
  };
  auto difference = [&](int j) -> Eigen::VectorXd {
    if (j == 0) return start_scale * (poses[1].translation - poses[0].translation);
    if (j == count) {
      return end_scale * (poses[count - 1].translation - poses[count - 2].translation);
    }
    return poses[j].translation - poses[j - 1].translation;
  };
  const Eigen::MatrixXd phantom = powers_[0].apply_power(-start_scale, poses[0].rotation);
  const Eigen::VectorXd phantom_translation = poses[0].translation - difference(0);
  for (int i = 0; i + 1 < count; ++i) {
    Segment s;
    s.base = i == 0 ? phantom : poses[i - 1].rotation;  // P_{i−1}
    s.base_translation = i == 0 ? phantom_translation : poses[i - 1].translation;
    for (int k = 0; k < 3; ++k) {
      const auto [power, scale] = omega(i + k);
      s.factors[k] = Factor{power, scale, difference(i + k)};
    }
    s.knots = local_knots(times_, i);
    segments_.push_back(std::move(s));
  }
}

std::array<double, 3> RotationSpline::weights(const Segment& s, double t) const {
  if (kind_ == Kind::kCatmullRom) {
    // Cumulative Bernstein weights of the cubic Bézier.
    const double x = (t - s.knots[0]) / (s.knots[1] - s.knots[0]);
    const double y = 1 - x;
    return {1 - y * y * y, x * x * (3 - 2 * x), x * x * x};
  }
  const std::array<double, 4> b = cubic_basis(s.knots, t);
  // β_k = Σ_{l ≥ k} N_l over the segment's basis functions N_{i−1} … N_{i+2}.
  return {b[1] + b[2] + b[3], b[2] + b[3], b[3]};
}

Pose RotationSpline::at(double t) const {
  t = std::clamp(t, times_.front(), times_.back());
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - times_.begin()) - 1,
                                              segments_.size() - 1);
  const Segment& s = segments_[i];
  const std::array<double, 3> beta = weights(s, t);
  Pose pose{s.base, s.base_translation};
  for (int k = 0; k < 3; ++k) {
    const Factor& f = s.factors[k];
    // exp(β_k·Ω_k) applied on the left, innermost first (world frame, as eq. 13).
    if (beta[k] != 0.0)
      pose.rotation = powers_[f.power].apply_power(f.scale * beta[k], pose.rotation);
    pose.translation += beta[k] * f.difference;
  }
  return pose;
}

}  // namespace ndr
