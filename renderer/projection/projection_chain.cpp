#include <ndrender/core/error.h>
#include <ndrender/projection/projection_chain.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ndr {

namespace {
// A point this close to an eye (as a fraction of the eye distance) counts as behind it: its image
// would be magnified f/near_i times, far outside any frame, and w_i → 0 divides by zero.
constexpr double kNearFraction = 1e-2;
// The floor of near_i for an eye distance of zero: still a strictly positive divisor.
constexpr double kMinNear = 1e-9;
}  // namespace

ProjectionChain::ProjectionChain(const Camera& camera, int dim)
    : kind_(camera.kind),
      perspective_(camera.kind != ProjectionKind::kOrthographic),
      stereographic_(camera.kind == ProjectionKind::kStereographic),
      dim_(dim) {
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
  // The stereographic step: the eye on the unit sphere's pole −e_n, focal length 1.
  if (stereographic_ && !steps_.empty()) steps_[0] = {1.0, 1.0, kNearFraction};
}

bool ProjectionChain::onto_sphere(double* y) const {
  double r2 = 0;
  for (int k = 0; k < dim_; ++k) r2 += y[k] * y[k];
  if (!(r2 > 0) || !std::isfinite(r2)) return false;  // the centre has no direction
  const double inv = 1 / std::sqrt(r2);
  for (int k = 0; k < dim_; ++k) y[k] *= inv;
  return true;
}

std::optional<ImageDepthMap> ProjectionChain::orthographic_map() const {
  if (perspective_) return std::nullopt;
  ImageDepthMap map{Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, dim_),
                    Eigen::Vector3d::Zero()};
  double f = 1;  // the product of the focal lengths of the steps so far
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    map.linear(2, removed_axis(s)) = f;
    map.offset.z() += steps_[s].eye_distance;
    f *= steps_[s].focal_length;
  }
  map.linear(0, 0) = f;
  map.linear(1, 1) = f;
  return map;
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
  double scale = step.focal_length;  // orthographic: y'_k = f·y_k
  if (perspective_) scale /= w;      // eq. 15: y'_k = f·y_k / (y_i + d)
  for (int k = 0; k < removed_axis(s); ++k) y[k] *= scale;
}

std::optional<double> ProjectionChain::project_steps(std::span<double> y, std::size_t count) const {
  double depth = 0;
  if (stereographic_ && count > 0 && !onto_sphere(y.data())) return std::nullopt;
  for (std::size_t s = 0; s < count; ++s) {
    const double w = y[removed_axis(s)] + steps_[s].eye_distance;  // distance from the eye
    if (perspective_ && w <= steps_[s].near)
      return std::nullopt;  // behind (or at) the eye: no image
    divide(s, y.data(), w);
    depth += w;
  }
  return depth;
}

void ProjectionChain::project_columns(const Eigen::Ref<const Eigen::MatrixXd>& block,
                                      Eigen::MatrixXd& rows,
                                      std::span<std::optional<ProjectedPoint>> out) const {
  NDR_DCHECK(block.rows() == dim_ && static_cast<Eigen::Index>(out.size()) == block.cols());
  const Eigen::Index m = block.cols();
  rows.resize(m, dim_ + 3);  // each point's coordinates (a row), then its scale, depth and behind
  rows.leftCols(dim_) = block.transpose();
  double* const scale = rows.col(dim_).data();
  double* const depth = rows.col(dim_ + 1).data();
  double* const behind = rows.col(dim_ + 2).data();
  std::fill_n(depth, m, 0.0);
  std::fill_n(behind, m, 0.0);
  const bool perspective = perspective_;
  if (stereographic_ && !steps_.empty()) {  // onto the unit sphere first, as onto_sphere()
    double* const r2 = scale;
    std::fill_n(r2, m, 0.0);
    for (int k = 0; k < dim_; ++k) {
      const double* const y_k = rows.col(k).data();
      for (Eigen::Index j = 0; j < m; ++j) r2[j] += y_k[j] * y_k[j];
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      const bool ok = r2[j] > 0 && std::isfinite(r2[j]);
      behind[j] += ok ? 0.0 : 1.0;
      r2[j] = ok ? 1 / std::sqrt(r2[j]) : 0.0;
    }
    for (int k = 0; k < dim_; ++k) {
      double* const y_k = rows.col(k).data();
      for (Eigen::Index j = 0; j < m; ++j) y_k[j] *= r2[j];
    }
  }
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    const Step& step = steps_[s];
    const int i = removed_axis(s);
    // project_steps and divide, point by point: w = y_i + d_i, behind when w ≤ near_i (then the
    // point's later values are never read), scale f_i / w, depth += w, y_k ·= scale for k < i.
    const double* const y_i = rows.col(i).data();
    for (Eigen::Index j = 0; j < m; ++j) {
      const double w = y_i[j] + step.eye_distance;
      if (perspective) {
        behind[j] += w <= step.near ? 1.0 : 0.0;
        scale[j] = step.focal_length / w;
      } else {
        scale[j] = step.focal_length;
      }
      depth[j] += w;
    }
    for (int k = 0; k < i; ++k) {
      double* const y_k = rows.col(k).data();
      for (Eigen::Index j = 0; j < m; ++j) y_k[j] *= scale[j];
    }
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    if (behind[j] > 0) {
      out[j] = std::nullopt;
    } else {
      out[j] = ProjectedPoint{{rows(j, 0), rows(j, 1)}, depth[j]};
    }
  }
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
  if (stereographic_ && !steps_.empty() && (!onto_sphere(pa) || !onto_sphere(pb)))
    return std::nullopt;
  ProjectedSegment out;
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    const Step& step = steps_[s];
    const int last = removed_axis(s);
    double wa = pa[last] + step.eye_distance;
    double wb = pb[last] + step.eye_distance;
    if (perspective_) {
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

void ProjectionChain::project_polygon(std::span<const double> corners, std::size_t count,
                                      std::vector<double>& scratch,
                                      std::vector<ProjectedPoint>& out) const {
  NDR_DCHECK(corners.size() >= count * static_cast<std::size_t>(dim_));
  out.clear();
  // A corner is dim_ coordinates and the depth so far: stride dim_ + 1. Two lists, ping-pong; a
  // convex polygon clipped by one plane gains at most one corner, a non-convex one at most one per
  // crossing: each list has room for 2·count + 2 · steps corners.
  const std::size_t stride = static_cast<std::size_t>(dim_) + 1;
  const std::size_t room = 2 * count + 2 * steps_.size() + 4;
  scratch.resize(2 * room * stride);
  double* from = scratch.data();
  double* to = scratch.data() + room * stride;
  for (std::size_t c = 0; c < count; ++c) {
    std::copy_n(corners.data() + c * dim_, dim_, from + c * stride);
    from[c * stride + dim_] = 0;
    if (stereographic_ && !steps_.empty() && !onto_sphere(from + c * stride)) return;
  }
  std::size_t n = count;
  for (std::size_t s = 0; s < steps_.size() && n > 0; ++s) {
    const Step& step = steps_[s];
    const int last = removed_axis(s);
    const auto w = [&](const double* p) { return p[last] + step.eye_distance; };
    if (perspective_) {
      // Sutherland–Hodgman: keep the corners with w > near, and add the crossing of every side
      // that passes the plane, at w = near exactly.
      std::size_t m = 0;
      for (std::size_t i = 0; i < n && m + 2 <= room; ++i) {
        const double* p = from + i * stride;
        const double* q = from + ((i + 1) % n) * stride;
        const double wp = w(p), wq = w(q);
        const bool p_in = wp > step.near, q_in = wq > step.near;
        if (p_in) std::copy_n(p, stride, to + m++ * stride);
        if (p_in != q_in) {
          const double t = (step.near - wp) / (wq - wp);
          double* r = to + m++ * stride;
          for (std::size_t k = 0; k < stride; ++k) r[k] = p[k] + t * (q[k] - p[k]);
          r[last] = step.near - step.eye_distance;  // exactly on the plane
        }
      }
      std::swap(from, to);
      n = m;
      if (n < 3) return;  // nothing (or a sliver with no area) in front of this eye
    }
    for (std::size_t i = 0; i < n; ++i) {
      double* p = from + i * stride;
      const double wp = w(p);
      divide(s, p, wp);
      p[dim_] += wp;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = from + i * stride;
    out.push_back({{p[0], p[1]}, p[dim_]});
  }
}

std::optional<ProjectedSegment> ProjectionChain::project_segment(const Eigen::VectorXd& a,
                                                                 const Eigen::VectorXd& b) const {
  std::vector<double> scratch(2 * static_cast<std::size_t>(dim_));
  return project_segment(std::span<const double>(a.data(), a.size()),
                         std::span<const double>(b.data(), b.size()), scratch);
}

}  // namespace ndr
