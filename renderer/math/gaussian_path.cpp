#include <ndrender/math/gaussian_path.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ndr {

GaussianPath::GaussianPath(std::vector<GaussianKey> keys, GaussianMethod method,
                           RotationInterpolation interpolation)
    : keys_(std::move(keys)), method_(method) {
  if (keys_.empty()) throw InputError("a Gaussian path needs at least one key");
  for (size_t i = 0; i < keys_.size(); ++i) {
    const std::string key = "key " + std::to_string(i);
    if (!std::isfinite(keys_[i].time)) throw InputError(key + ": the time must be a finite number");
    check_gaussian(keys_[i].gaussian, named_input(key));
    if (i > 0) {
      if (!(keys_[i].time > keys_[i - 1].time)) {
        throw InputError(key + ": time " + std::to_string(keys_[i].time) + " is not after key " +
                         std::to_string(i - 1) + "'s " + std::to_string(keys_[i - 1].time) +
                         "; key times must increase strictly");
      }
      if (keys_[i].gaussian.mean.size() != keys_[0].gaussian.mean.size()) {
        throw InputError(key + ": a " + std::to_string(keys_[i].gaussian.mean.size()) +
                         "-D Gaussian in a path of " +
                         std::to_string(keys_[0].gaussian.mean.size()) + "-D keys");
      }
    }
  }
  if (interpolation == RotationInterpolation::kGeodesic) {
    segments_.reserve(keys_.size() - 1);
    for (size_t i = 0; i + 1 < keys_.size(); ++i) {
      segments_.emplace_back(keys_[i].gaussian, keys_[i + 1].gaussian, method_);
    }
    return;
  }
  if (!follows_axes(method_)) {
    throw InputError(to_string(interpolation) +
                     " interpolation of Gaussian keys follows their axes, so it needs the method "
                     "\"paper\" or \"paper-matched\", not \"" +
                     to_string(method_) + "\"");
  }
  if (keys_.size() < 2) return;  // a single key holds
  // The chain of matched frames A_i (see the header), each pose (A_i, (μ_i, √λ_i)).
  const Eigen::Index n = keys_[0].gaussian.mean.size();
  std::vector<double> times;
  std::vector<Pose> poses;
  GaussianFrame previous;
  for (size_t i = 0; i < keys_.size(); ++i) {
    GaussianFrame frame = principal_frame(keys_[i].gaussian);
    if (i > 0) {
      const EigenMatching m =
          match_frames(previous, frame, method_ == GaussianMethod::kPaperMatched);
      frame.axes = m.axes1;
      frame.axis_lengths = m.lengths1;
    }
    Eigen::VectorXd stacked(2 * n);
    stacked << frame.mean, frame.axis_lengths;
    times.push_back(keys_[i].time);
    poses.push_back({frame.axes, stacked});
    previous = std::move(frame);
  }
  spline_.emplace(interpolation == RotationInterpolation::kCatmullRom
                      ? RotationSpline::Kind::kCatmullRom
                      : RotationSpline::Kind::kBSpline,
                  times, poses);
}

GaussianFrame GaussianPath::spline_frame_at(double t) const {
  const Pose pose = spline_->at(eased_time(t));  // clamped to the keys' range: holds outside it
  const Eigen::Index n = pose.rotation.rows();
  return {pose.translation.head(n), pose.rotation, pose.translation.tail(n).cwiseAbs()};
}

GaussianPath::Place GaussianPath::locate(double t) const {
  Place place;
  if (keys_.size() < 2 || !(t > keys_.front().time)) return place;  // holds the first key
  if (t >= keys_.back().time) {
    place.key = static_cast<int>(keys_.size()) - 1;
    return place;
  }
  // The first key after t; t lies in the segment before it.
  const auto next =
      std::upper_bound(keys_.begin(), keys_.end(), t,
                       [](double time, const GaussianKey& k) { return time < k.time; });
  const int i = static_cast<int>(next - keys_.begin()) - 1;
  place.segment = i;
  place.x = (t - keys_[i].time) / (keys_[i + 1].time - keys_[i].time);
  // Easing remaps x before eqs. 16-19 (easing.h): same path, other timing.
  const Easing& ease = keys_[i + 1].ease;
  if (ease.kind() != Easing::Kind::kLinear) place.x = ease(place.x);
  return place;
}

double GaussianPath::eased_time(double t) const {
  const Place p = locate(t);
  if (p.segment < 0 || keys_[p.segment + 1].ease.kind() == Easing::Kind::kLinear) return t;
  const double ta = keys_[p.segment].time, tb = keys_[p.segment + 1].time;
  return ta + p.x * (tb - ta);
}

Gaussian GaussianPath::at(double t) const {
  if (keys_.empty()) return {};
  if (spline_) {
    const GaussianFrame f = spline_frame_at(t);
    // eq. 19 with the spline's frame and lengths.
    Gaussian g{f.mean, symmetrized(f.axes * f.axis_lengths.array().square().matrix().asDiagonal() *
                                   f.axes.transpose())};
    check_interpolated_gaussian(g, "t", t, "the spline through the keys",
                                "a spline of axis lengths can overshoot through 0 between keys "
                                "far apart in size");
    return g;
  }
  const Place p = locate(t);
  return p.segment < 0 ? keys_[p.key].gaussian : segments_[p.segment].at(p.x);
}

GaussianFrame GaussianPath::frame_at(double t) const {
  if (keys_.empty()) return {};
  if (spline_) return spline_frame_at(t);
  const Place p = locate(t);
  if (p.segment >= 0) return segments_[p.segment].frame_at(p.x);
  // Holding a key: use the adjacent segment's frame at its end, so that the axes do not jump
  // (for the paper's method the segment's matched axis order may differ from principal_frame's).
  if (segments_.empty()) return principal_frame(keys_[p.key].gaussian);
  return p.key == 0 ? segments_.front().frame_at(0.0) : segments_.back().frame_at(1.0);
}

const std::vector<GaussianKey>& GaussianPath::keys() const { return keys_; }

}  // namespace ndr
