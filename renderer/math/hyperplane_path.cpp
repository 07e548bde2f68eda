#include <ndrender/core/error.h>
#include <ndrender/math/hyperplane_path.h>

#include <algorithm>
#include <cmath>

namespace ndr {

HyperplanePath::HyperplanePath(std::vector<HyperplaneKey> keys) : keys_(std::move(keys)) {
  NDR_DCHECK(!keys_.empty());
  for (std::size_t i = 1; i < keys_.size(); ++i) {
    NDR_DCHECK(keys_[i].time > keys_[i - 1].time);
    NDR_DCHECK(keys_[i].plane.normal.dot(keys_[i - 1].plane.normal) > -1 + kOppositeNormals);
  }
}

Hyperplane HyperplanePath::at(double t) const {
  if (keys_.size() == 1 || t <= keys_.front().time) return keys_.front().plane;
  if (t >= keys_.back().time) return keys_.back().plane;
  // The segment [a, b] holding t: the first key after t is b.
  const auto after =
      std::upper_bound(keys_.begin(), keys_.end(), t,
                       [](double time, const HyperplaneKey& k) { return time < k.time; });
  const HyperplaneKey& b = *after;
  const HyperplaneKey& a = *(after - 1);
  const double x = b.ease((t - a.time) / (b.time - a.time));
  Hyperplane out;
  out.offset = (1 - x) * a.plane.offset + x * b.plane.offset;
  // θ from atan2 of the chord lengths, accurate at small and large angles alike.
  const Eigen::VectorXd& na = a.plane.normal;
  const Eigen::VectorXd& nb = b.plane.normal;
  const double theta = 2 * std::atan2((nb - na).norm(), (nb + na).norm());
  if (theta < 1e-12) {
    out.normal = ((1 - x) * na + x * nb).normalized();
    return out;
  }
  const double s = std::sin(theta);
  out.normal = (std::sin((1 - x) * theta) / s) * na + (std::sin(x * theta) / s) * nb;
  out.normal.normalize();  // unit to rounding already; keeps |n| = 1 from drifting
  return out;
}

}  // namespace ndr
