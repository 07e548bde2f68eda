#include "math/gaussian_path.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ndr {

GaussianPath::GaussianPath(std::vector<GaussianKey> keys, GaussianMethod method)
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
                         "-D Gaussian in a path of " + std::to_string(keys_[0].gaussian.mean.size()) +
                         "-D keys");
      }
    }
  }
  segments_.reserve(keys_.size() - 1);
  for (size_t i = 0; i + 1 < keys_.size(); ++i) {
    segments_.emplace_back(keys_[i].gaussian, keys_[i + 1].gaussian, method_);
  }
}

GaussianPath::Place GaussianPath::locate(double t) const {
  Place place;
  if (keys_.size() < 2 || !(t > keys_.front().time)) return place;  // holds the first key
  if (t >= keys_.back().time) {
    place.key = static_cast<int>(keys_.size()) - 1;
    return place;
  }
  // The first key after t; t lies in the segment before it.
  const auto next = std::upper_bound(keys_.begin(), keys_.end(), t,
                                     [](double time, const GaussianKey& k) { return time < k.time; });
  const int i = static_cast<int>(next - keys_.begin()) - 1;
  place.segment = i;
  place.x = (t - keys_[i].time) / (keys_[i + 1].time - keys_[i].time);
  return place;
}

Gaussian GaussianPath::at(double t) const {
  if (keys_.empty()) return {};
  const Place p = locate(t);
  return p.segment < 0 ? keys_[p.key].gaussian : segments_[p.segment].at(p.x);
}

GaussianFrame GaussianPath::frame_at(double t) const {
  if (keys_.empty()) return {};
  const Place p = locate(t);
  if (p.segment >= 0) return segments_[p.segment].frame_at(p.x);
  // Holding a key: use the adjacent segment's frame at its end, so that the axes do not jump
  // (for the paper's method the segment's matched axis order may differ from principal_frame's).
  if (segments_.empty()) return principal_frame(keys_[p.key].gaussian);
  return p.key == 0 ? segments_.front().frame_at(0.0) : segments_.back().frame_at(1.0);
}

const std::vector<GaussianKey>& GaussianPath::keys() const { return keys_; }

}  // namespace ndr
