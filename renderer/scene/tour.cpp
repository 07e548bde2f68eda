#include <ndrender/core/error.h>
#include <ndrender/math/haar_rotation.h>
#include <ndrender/math/plane_geodesic.h>
#include <ndrender/math/rotation_power.h>
#include <ndrender/scene/tour.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ndr {
namespace {

// ‖θ‖ of the rotation geodesic from a to b.
double rotation_step_length(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return RotationPower(b * a.transpose()).angles().norm();
}

// The time of every key: steps of F frames, or of ℓ_m/ω frames (the loop rounded to whole frames).
std::vector<double> key_times(const std::vector<double>& lengths, const TourTiming& timing,
                              bool loop) {
  std::vector<double> times{0.0};
  for (std::size_t m = 0; m < lengths.size(); ++m) {
    double step = 0;
    if (timing.frames_per_target) {
      step = *timing.frames_per_target;
    } else {
      step = lengths[m] / *timing.radians_per_frame;
      if (!(step > 0))
        throw InputError("tour targets " + std::to_string(m) + " and " +
                         std::to_string(loop && m + 1 == lengths.size() ? 0 : m + 1) +
                         " are the same view, so at an angular_speed the step between them takes "
                         "no time; expected different targets (or frames_per_target)");
    }
    times.push_back(times.back() + step);
  }
  if (loop && timing.radians_per_frame && times.size() > 1) {
    const double total = times.back();
    const double scale = std::max(1.0, std::round(total)) / total;
    for (double& t : times) t *= scale;
  }
  return times;
}

}  // namespace

std::vector<Eigen::MatrixXd> grand_tour_targets(int n, int count, std::uint64_t seed) {
  PortableRandom random(seed);
  std::vector<Eigen::MatrixXd> targets;
  targets.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) targets.push_back(haar_rotation(n, random));
  return targets;
}

std::vector<PoseKey> tour_keys(const std::vector<Eigen::MatrixXd>& targets,
                               const TourTiming& timing, bool loop, const Easing& ease) {
  const std::size_t count = targets.size() + (loop && targets.size() > 1 ? 1 : 0);
  std::vector<double> lengths;
  if (timing.radians_per_frame)
    for (std::size_t m = 0; m + 1 < count; ++m)
      lengths.push_back(rotation_step_length(targets[m], targets[(m + 1) % targets.size()]));
  else
    lengths.assign(count - 1, 0.0);
  const std::vector<double> times = key_times(lengths, timing, loop);
  std::vector<PoseKey> keys;
  for (std::size_t m = 0; m < count; ++m) {
    const Eigen::MatrixXd& r = targets[m % targets.size()];
    PoseKey key{times[m], Pose{r, Eigen::VectorXd::Zero(r.rows())}};
    key.ease = ease;
    keys.push_back(std::move(key));
  }
  return keys;
}

std::vector<PoseKey> tour_keys(const std::vector<Eigen::MatrixXd>& targets, int frames_per_target,
                               bool loop, const Easing& ease) {
  return tour_keys(targets, TourTiming{static_cast<double>(frames_per_target), std::nullopt}, loop,
                   ease);
}

Eigen::MatrixXd projection_frame(const Eigen::MatrixXd& rotation, int d) {
  return rotation.topRows(d).transpose();
}

std::vector<PoseKey> plane_tour_keys(const std::vector<Eigen::MatrixXd>& targets, int d,
                                     const TourTiming& timing, bool loop, const Easing& ease) {
  NDR_DCHECK(!targets.empty());
  std::vector<Eigen::MatrixXd> frames;
  for (const Eigen::MatrixXd& r : targets) frames.push_back(projection_frame(r, d));
  return plane_tour_keys(targets.front(), frames, timing, loop, ease);
}

std::vector<PoseKey> plane_tour_keys(const Eigen::MatrixXd& start,
                                     const std::vector<Eigen::MatrixXd>& frames,
                                     const TourTiming& timing, bool loop, const Easing& ease) {
  const Eigen::Index n = start.rows();
  const int d = frames.empty() ? 2 : static_cast<int>(frames.front().cols());
  std::vector<PoseKey> keys{PoseKey{0.0, Pose{start, Eigen::VectorXd::Zero(n)}}};
  std::vector<double> lengths;
  Eigen::MatrixXd carried = start;
  for (std::size_t m = 1; m < frames.size(); ++m) {
    const PlaneGeodesic step(projection_frame(carried, d), frames[m]);
    const RelativeTurn local = step.turn();
    // R(x) = R_m·Q(x)ᵀ = exp(x·L)·R_m: the planes (R_m·Gaᵢ, R_m·G⊥ᵢ), turned by −τᵢ.
    RelativeTurn world(carried * local.basis(), -local.angles());
    carried = world.at(1.0) * carried;  // as PosePath accumulates a relative key
    PoseKey key{0.0, Pose{Eigen::MatrixXd(), Eigen::VectorXd::Zero(n)}};
    key.turn = std::move(world);
    keys.push_back(std::move(key));
    lengths.push_back(step.length());
  }
  if (loop && frames.size() > 1) {
    keys.push_back(PoseKey{0.0, Pose{start, Eigen::VectorXd::Zero(n)}});
    lengths.push_back(rotation_step_length(carried, start));
  }
  const std::vector<double> times = key_times(lengths, timing, loop);
  for (std::size_t m = 0; m < keys.size(); ++m) {
    keys[m].time = times[m];
    keys[m].ease = ease;
  }
  return keys;
}

}  // namespace ndr
