// PosePath: closed-form evaluation of a pose through keys (paper eq. 13 for the geodesic).
#include <ndrender/core/number_text.h>
#include <ndrender/math/pose_path.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ndr {

std::optional<RotationInterpolation> parse_rotation_interpolation(const std::string& name) {
  if (name == "geodesic") return RotationInterpolation::kGeodesic;
  if (name == "catmull-rom") return RotationInterpolation::kCatmullRom;
  if (name == "bspline") return RotationInterpolation::kBSpline;
  return std::nullopt;
}

std::string to_string(RotationInterpolation method) {
  switch (method) {
    case RotationInterpolation::kGeodesic:
      return "geodesic";
    case RotationInterpolation::kCatmullRom:
      return "catmull-rom";
    case RotationInterpolation::kBSpline:
      return "bspline";
  }
  return "geodesic";
}

namespace {

std::string key_label(std::size_t i, double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return "pose key " + std::to_string(i) + " (t = " + buf + ")";
}

SourceLocation labelled(const std::string& name) {
  SourceLocation where;
  where.file = name;
  return where;
}

}  // namespace

PathKeyCost path_key_cost(RotationInterpolation method) {
  return method == RotationInterpolation::kCatmullRom ? PathKeyCost{7.5, 1152}
                                                      : PathKeyCost{4.5, 640};
}

double pose_path_bytes(int n, double keys, RotationInterpolation method) {
  const PathKeyCost cost = path_key_cost(method);
  return keys * (cost.matrices * 8.0 * n * n + cost.bytes);
}

double spline_key_count(const std::vector<double>& turn_angles) {
  constexpr double kLargestStep = 0.5 * 3.14159265358979323846;
  double count = 0;
  for (const double angle : turn_angles)
    count += angle > kLargestStep ? std::ceil(angle / kLargestStep) : 1;
  return count;
}

std::string pose_path_size_problem(int n, double keys, RotationInterpolation method) {
  const double bytes = pose_path_bytes(n, keys, method);
  if (bytes <= kMaxPathBytes) return {};
  return format_count(keys) + " keys of " + std::to_string(n) + "×" + std::to_string(n) +
         " rotations (about " + format_bytes(bytes) + "); the limit is " +
         format_bytes(kMaxPathBytes) + " a path";
}

double PosePath::memory_bytes() const {
  if (keys_.empty()) return 0;
  const int n = static_cast<int>(keys_.front().pose.translation.size());
  if (method_ == RotationInterpolation::kGeodesic)
    return pose_path_bytes(n, double(keys_.size()), method_);
  std::vector<double> angles;
  for (const PoseKey& k : keys_) angles.push_back(k.turn ? k.turn->largest_angle() : 0.0);
  return pose_path_bytes(n, spline_key_count(angles), method_);
}

PosePath::PosePath(std::vector<PoseKey> keys, RotationInterpolation method)
    : keys_(std::move(keys)), method_(method) {
  if (keys_.empty()) return;
  const Eigen::Index n = keys_.front().pose.translation.size();
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i].turn) {
      if (i == 0)
        throw InputError(key_label(i, keys_[i].time) +
                         " is a relative turn, but there is no key before it to turn from");
      if (keys_[i].turn->dim() != n)
        throw InputError(key_label(i, keys_[i].time) + " turns in " +
                         std::to_string(keys_[i].turn->dim()) + "-D, not " + std::to_string(n) +
                         "-D like key 0");
      // R_b = exp(L)·R_a, from the pose before it as accumulated.
      keys_[i].pose.rotation = keys_[i].turn->at(1.0) * keys_[i - 1].pose.rotation;
    }
    const Pose& p = keys_[i].pose;
    if (p.rotation.rows() != n || p.rotation.cols() != n || p.translation.size() != n) {
      throw InputError(key_label(i, keys_[i].time) + " is not " + std::to_string(n) +
                       "-D like key 0 (rotation " + std::to_string(p.rotation.rows()) + "x" +
                       std::to_string(p.rotation.cols()) + ", translation of size " +
                       std::to_string(p.translation.size()) + ")");
    }
    if (i > 0 && !(keys_[i].time > keys_[i - 1].time)) {
      throw InputError(key_label(i, keys_[i].time) +
                       " does not come after the key before it (times "
                       "must increase strictly)");
    }
    if (!p.translation.allFinite()) {
      throw InputError(key_label(i, keys_[i].time) + " has a NaN or Inf translation");
    }
    check_rotation(p.rotation, RotationTolerance{}, labelled(key_label(i, keys_[i].time)));
  }
  if (method_ != RotationInterpolation::kGeodesic) {
    if (keys_.size() < 2) return;
    std::vector<double> times;
    std::vector<Pose> poses;
    for (const PoseKey& k : spline_keys()) {
      times.push_back(k.time);
      poses.push_back(k.pose);
    }
    spline_.emplace(method_ == RotationInterpolation::kCatmullRom
                        ? RotationSpline::Kind::kCatmullRom
                        : RotationSpline::Kind::kBSpline,
                    times, poses);
    return;
  }
  // One decomposition per segment, at construction; at() is then one matrix product (eq. 13).
  segments_.reserve(keys_.size() - 1);
  for (std::size_t i = 0; i + 1 < keys_.size(); ++i) {
    const Eigen::MatrixXd& ra = keys_[i].pose.rotation;
    GeodesicSegment segment;
    if (keys_[i + 1].turn) {
      segment.turn = *keys_[i + 1].turn;  // R(x) = exp(x·L)·R_a
      segment.basis_t_start = segment.turn->basis_transposed() * ra;
    } else {
      const Eigen::MatrixXd relative = keys_[i + 1].pose.rotation * ra.transpose();  // R_{a→b}
      // The product of two rotations each within the tolerance is within twice of it.
      RotationTolerance tolerance;
      tolerance.orthogonality *= 3;
      segment.relative.emplace(relative, tolerance);
      segment.basis_t_start = segment.relative->rotating_basis_transposed() * ra;
    }
    segments_.push_back(std::move(segment));
  }
}

// The keys the splines pass through: the keys, with each relative turn whose largest angle
// exceeds 90° cut into equal steps of at most 90° along exp(x·L), so that each step's principal
// log (which the splines take) is that step of L.
std::vector<PoseKey> PosePath::spline_keys() const {
  constexpr double kLargestStep = 0.5 * 3.14159265358979323846;
  std::vector<PoseKey> out;
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    const PoseKey& b = keys_[i];
    if (b.turn && b.turn->largest_angle() > kLargestStep) {
      const PoseKey& a = keys_[i - 1];
      const int steps = static_cast<int>(std::ceil(b.turn->largest_angle() / kLargestStep));
      for (int m = 1; m < steps; ++m) {
        const double x = static_cast<double>(m) / steps;
        out.push_back({a.time + x * (b.time - a.time),
                       Pose{b.turn->at(x) * a.pose.rotation,
                            (1.0 - x) * a.pose.translation + x * b.pose.translation},
                       std::nullopt, Easing()});
      }
    }
    out.push_back({b.time, b.pose, std::nullopt, Easing()});
  }
  return out;
}

void PosePath::set_spin(PoseSpin spin) {
  NDR_DCHECK(spin.period > 0);
  spin_ = std::move(spin);
}

Pose PosePath::at(double t, int dim_if_empty) const {
  Pose pose = keyed_at(t, dim_if_empty);
  if (spin_ && spin_->generator.angles().size() > 0) {
    // exp((t / period)·S)·R_keys(t), in the low-rank form R + D·(Bᵀ R).
    const RelativeTurn& s = spin_->generator;
    const Eigen::MatrixXd projected = s.basis_transposed() * pose.rotation;
    pose.rotation.noalias() += s.delta(t / spin_->period) * projected;
  }
  return pose;
}

Pose PosePath::keyed_at(double t, int dim_if_empty) const {
  if (keys_.empty()) return Pose::identity(dim_if_empty);
  // Hold outside the keys.
  if (!(t > keys_.front().time)) return keys_.front().pose;
  if (!(t < keys_.back().time)) return keys_.back().pose;
  // Segment k with t_k ≤ t < t_{k+1}.
  const auto it = std::upper_bound(keys_.begin(), keys_.end(), t,
                                   [](double v, const PoseKey& k) { return v < k.time; });
  const std::size_t k = static_cast<std::size_t>(it - keys_.begin()) - 1;
  const PoseKey& a = keys_[k];
  const PoseKey& b = keys_[k + 1];
  const bool eased = b.ease.kind() != Easing::Kind::kLinear;
  const double x =
      eased ? b.ease((t - a.time) / (b.time - a.time)) : (t - a.time) / (b.time - a.time);
  if (spline_) return spline_->at(eased ? a.time + x * (b.time - a.time) : t);
  const GeodesicSegment& segment = segments_[k];
  Pose pose;
  // Eq. 13: R(t) = R_{a→b}^x · R_a = R_a + D(x)·(R''_aᵀ R_a); a relative key: exp(x·L)·R_a.
  pose.rotation = a.pose.rotation;
  if (segment.turn) {
    if (segment.turn->angles().size() > 0)
      pose.rotation.noalias() += segment.turn->delta(x) * segment.basis_t_start;
  } else if (segment.relative->rotating_planes() > 0) {
    pose.rotation.noalias() += segment.relative->rotated_basis_delta(x) * segment.basis_t_start;
  }
  pose.translation = (1.0 - x) * a.pose.translation + x * b.pose.translation;
  return pose;
}

const std::vector<PoseKey>& PosePath::keys() const { return keys_; }
RotationInterpolation PosePath::method() const { return method_; }

}  // namespace ndr
