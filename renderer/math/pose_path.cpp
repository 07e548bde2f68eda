// PosePath: closed-form evaluation of a pose through keys (paper eq. 13 for the geodesic).
#include "math/pose_path.h"

#include <algorithm>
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

PosePath::PosePath(std::vector<PoseKey> keys, RotationInterpolation method)
    : keys_(std::move(keys)), method_(method) {
  if (keys_.empty()) return;
  const Eigen::Index n = keys_.front().pose.rotation.rows();
  for (std::size_t i = 0; i < keys_.size(); ++i) {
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
    for (const PoseKey& k : keys_) {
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
    const Eigen::MatrixXd relative = keys_[i + 1].pose.rotation * ra.transpose();  // R_{a→b}
    // The product of two rotations each within the tolerance is within twice of it.
    RotationTolerance tolerance;
    tolerance.orthogonality *= 3;
    GeodesicSegment segment{RotationPower(relative, tolerance), Eigen::MatrixXd()};
    segment.basis_t_start = segment.relative.rotating_basis_transposed() * ra;
    segments_.push_back(std::move(segment));
  }
}

Pose PosePath::at(double t, int dim_if_empty) const {
  if (keys_.empty()) return Pose::identity(dim_if_empty);
  // Hold outside the keys.
  if (!(t > keys_.front().time)) return keys_.front().pose;
  if (!(t < keys_.back().time)) return keys_.back().pose;
  if (spline_) return spline_->at(t);
  // Segment k with t_k ≤ t < t_{k+1}.
  const auto it = std::upper_bound(keys_.begin(), keys_.end(), t,
                                   [](double v, const PoseKey& k) { return v < k.time; });
  const std::size_t k = static_cast<std::size_t>(it - keys_.begin()) - 1;
  const PoseKey& a = keys_[k];
  const PoseKey& b = keys_[k + 1];
  const double x = (t - a.time) / (b.time - a.time);
  const GeodesicSegment& segment = segments_[k];
  Pose pose;
  // Eq. 13: R(t) = R_{a→b}^x · R_a = R_a + D(x)·(R''_aᵀ R_a).
  pose.rotation = a.pose.rotation;
  if (segment.relative.rotating_planes() > 0) {
    pose.rotation.noalias() += segment.relative.rotated_basis_delta(x) * segment.basis_t_start;
  }
  pose.translation = (1.0 - x) * a.pose.translation + x * b.pose.translation;
  return pose;
}

const std::vector<PoseKey>& PosePath::keys() const { return keys_; }
RotationInterpolation PosePath::method() const { return method_; }

}  // namespace ndr
