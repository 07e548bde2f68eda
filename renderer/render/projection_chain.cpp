#include "render/projection_chain.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace ndr {

namespace {
// A point this close to an eye (as a fraction of the eye distance) counts as behind it: its image
// would be magnified f/near_i times, far outside any frame, and w_i → 0 divides by zero.
constexpr double kNearFraction = 1e-2;
// The floor of near_i for an eye distance of zero: still a strictly positive divisor.
constexpr double kMinNear = 1e-9;
}  // namespace

ProjectionChain::ProjectionChain(const Camera& camera, int dim) : kind_(camera.kind), dim_(dim) {
  if (dim < 2)
    throw InputError("projection: the dimension must be at least 2, got " + std::to_string(dim));
  const auto needed = static_cast<std::size_t>(dim - 2);
  if (camera.steps.size() != needed && !(camera.steps.size() == 1 && needed > 0) &&
      !(camera.steps.empty() && needed == 0)) {
    throw InputError("projection: a " + std::to_string(dim) + "-D camera needs " +
                     std::to_string(needed) + " projection steps (or one for all), got " +
                     std::to_string(camera.steps.size()));
  }
  steps_.reserve(needed);
  for (std::size_t s = 0; s < needed; ++s) {
    const ProjectionStep& step = camera.steps.size() == 1 ? camera.steps[0] : camera.steps[s];
    steps_.push_back({step.focal_length, step.eye_distance,
                      std::max(kNearFraction * std::abs(step.eye_distance), kMinNear)});
  }
}

std::optional<ProjectedPoint> ProjectionChain::project(
    const Eigen::Ref<const Eigen::VectorXd>& view) const {
  NDR_DCHECK(view.size() == dim_);
  std::vector<double> y(view.data(), view.data() + dim_);
  return project_in_place(y);
}

// Eq. 15 of step s on one point: y'_k = f·y_k / w (perspective) or f·y_k (orthographic), k < i,
// for the y_i with eye-space distance w = y_i + d_i.
void ProjectionChain::divide(std::size_t s, double* y, double w) const {
  const Step& step = steps_[s];
  double scale = step.focal_length;                       // orthographic: y'_k = f·y_k
  if (kind_ == ProjectionKind::kPerspective) scale /= w;  // eq. 15: y'_k = f·y_k / (y_i + d)
  for (int k = 0; k < removed_axis(s); ++k) y[k] *= scale;
}

std::optional<double> ProjectionChain::project_steps(std::span<double> y, std::size_t count) const {
  double depth = 0;
  for (std::size_t s = 0; s < count; ++s) {
    const double w = y[removed_axis(s)] + steps_[s].eye_distance;  // distance from the eye
    if (kind_ == ProjectionKind::kPerspective && w <= steps_[s].near)
      return std::nullopt;  // behind (or at) the eye: no image
    divide(s, y.data(), w);
    depth += w;
  }
  return depth;
}

std::optional<ProjectedPoint> ProjectionChain::project_in_place(std::span<double> y) const {
  NDR_DCHECK(static_cast<int>(y.size()) == dim_);
  const std::optional<double> depth = project_steps(y, steps_.size());
  if (!depth) return std::nullopt;
  return ProjectedPoint{{y[0], y[1]}, *depth};
}

// Every step but the last.
std::optional<ProjectedPoint3> ProjectionChain::project_to_3d_in_place(std::span<double> y) const {
  NDR_DCHECK(static_cast<int>(y.size()) == dim_ && dim_ >= 3);
  const std::optional<double> depth = project_steps(y, steps_.size() - 1);
  if (!depth) return std::nullopt;
  return ProjectedPoint3{{y[0], y[1], y[2]}, *depth};
}

std::optional<ProjectedSegment> ProjectionChain::project_segment(std::span<const double> a,
                                                                 std::span<const double> b,
                                                                 std::span<double> scratch) const {
  NDR_DCHECK(static_cast<int>(a.size()) == dim_ && static_cast<int>(b.size()) == dim_);
  NDR_DCHECK(static_cast<int>(scratch.size()) >= 2 * dim_);
  double* pa = scratch.data();
  double* pb = scratch.data() + dim_;
  std::copy(a.begin(), a.end(), pa);
  std::copy(b.begin(), b.end(), pb);
  ProjectedSegment out;
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    const Step& step = steps_[s];
    const int last = removed_axis(s);
    double wa = pa[last] + step.eye_distance;
    double wb = pb[last] + step.eye_distance;
    if (kind_ == ProjectionKind::kPerspective) {
      if (wa <= step.near && wb <= step.near) return std::nullopt;  // wholly behind this eye
      // Clip in this step's space, where the segment is still straight: move the end that is
      // behind the eye to the point of the segment at w = near (linear in the parameter).
      if (wa <= step.near || wb <= step.near) {
        const bool a_behind = wa <= step.near;
        double* behind = a_behind ? pa : pb;
        const double* front = a_behind ? pb : pa;
        const double w_behind = a_behind ? wa : wb;
        const double w_front = a_behind ? wb : wa;
        const double t =
            (step.near - w_behind) / (w_front - w_behind);  // w_front > near ≥ w_behind
        for (int k = 0; k < last; ++k) behind[k] += t * (front[k] - behind[k]);
        (a_behind ? wa : wb) = step.near;
        out.clipped = true;
      }
    }
    divide(s, pa, wa);
    divide(s, pb, wb);
    out.a.depth += wa;
    out.b.depth += wb;
  }
  out.a.image = {pa[0], pa[1]};
  out.b.image = {pb[0], pb[1]};
  return out;
}

std::optional<ProjectedSegment> ProjectionChain::project_segment(const Eigen::VectorXd& a,
                                                                 const Eigen::VectorXd& b) const {
  std::vector<double> scratch(2 * static_cast<std::size_t>(dim_));
  return project_segment(std::span<const double>(a.data(), a.size()),
                         std::span<const double>(b.data(), b.size()), scratch);
}

}  // namespace ndr
