#include <ndrender/math/haar_rotation.h>
#include <ndrender/scene/tour.h>

namespace ndr {

std::vector<Eigen::MatrixXd> grand_tour_targets(int n, int count, std::uint64_t seed) {
  PortableRandom random(seed);
  std::vector<Eigen::MatrixXd> targets;
  targets.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) targets.push_back(haar_rotation(n, random));
  return targets;
}

std::vector<PoseKey> tour_keys(const std::vector<Eigen::MatrixXd>& targets, int frames_per_target,
                               bool loop, const Easing& ease) {
  std::vector<PoseKey> keys;
  const std::size_t count = targets.size() + (loop && targets.size() > 1 ? 1 : 0);
  for (std::size_t m = 0; m < count; ++m) {
    const Eigen::MatrixXd& r = targets[m % targets.size()];
    PoseKey key{static_cast<double>(m) * frames_per_target,
                Pose{r, Eigen::VectorXd::Zero(r.rows())}};
    key.ease = ease;
    keys.push_back(std::move(key));
  }
  return keys;
}

}  // namespace ndr
