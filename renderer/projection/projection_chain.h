#pragma once
// ProjectionChain: the paper's chain of perspective projections n-D → (n−1)-D → … → 2-D
// (eqs. 14-15, method.md §3), image2_from_view_n.
//
// One step removes the last coordinate y_i of an i-D point (i = n, n−1, …, 3):
//   y'_k = f_i · y_k / (y_i + d_i),   k < i            (perspective, eq. 15 with eye distance d_i)
//   y'_k = f_i · y_k                                   (orthographic option)
// The eye of step i sits at y_i = −d_i and looks along +y_i. A point whose distance from the eye
// w_i = y_i + d_i is at most near_i is behind the eye: project() returns nullopt for it, and
// project_segment() clips a segment at w_i = near_i IN THAT STEP'S SPACE before dividing, so an
// edge that passes behind an eye is shortened, never drawn through infinity. A perspective step
// maps segments in front of the eye to segments, so clipping step by step is exact.
//
// Depth: the coordinates the projection removed. depth = Σ_i w_i = Σ_i (y_i + d_i), each w_i in
// the space its step removes it from. For n = 3 this is the usual camera-space Z; larger means
// farther along the removed axes. Depth cueing and the EXR Z channel use it.
//
// Stereographic (ProjectionKind::kStereographic, maths notes §14): the first step takes the point
// radially onto the unit sphere Sⁿ⁻¹, x = y/|y|, and projects it from the pole −e_n onto the
// hyperplane x_n = 0:  x'_k = x_k / (1 + x_n),  k < n. That is the perspective step with the eye
// on the sphere (d = 1) and f = 1, so it shares the perspective step's code, its near plane
// (w = 1 + x_n ≤ 0.01: the points nearest the pole have no image) and its depth w. The later
// steps are perspective steps with the camera's focal lengths and eye distances (the camera's
// values for the first step are not used). The origin has no direction and no image. Straight
// segments and polygons are taken through the chain as chords between their corners' images on
// the sphere; the true images of edges, great-circle arcs, are drawn by arc_curve.h.

#include <ndrender/scene/scene.h>

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <vector>

namespace ndr {

struct ProjectedPoint {
  Eigen::Vector2d image;  // on the final 2-D image plane (before framing)
  double depth = 0;       // Σ_i (y_i + d_i)
};

// The chain stopped at 3-D (see ProjectionChain::project_to_3d_in_place).
struct ProjectedPoint3 {
  Eigen::Vector3d view3 = Eigen::Vector3d::Zero();  // (y_1, y_2, y_3) after removing y_n … y_4
  double depth = 0;                                 // Σ (y_i + d_i) over those steps only
};

struct ProjectedSegment {
  ProjectedPoint a, b;
  bool clipped = false;  // an end was moved to a near plane
};

// An affine map onto (image x, image y, depth): out = linear·y + offset (linear: 3 × n).
struct ImageDepthMap {
  Eigen::Matrix<double, 3, Eigen::Dynamic> linear;
  Eigen::Vector3d offset;
};

class ProjectionChain {
 public:
  // camera.steps holds n−2 steps (one per removed axis), or a single step that serves them all.
  // Throws InputError if the count fits neither, or if n < 2.
  ProjectionChain(const Camera& camera, int dim);

  int dim() const { return dim_; }
  bool stereographic() const { return stereographic_; }
  int step_count() const { return static_cast<int>(steps_.size()); }
  ProjectionKind kind() const { return kind_; }
  // near_i of step s (s = 0 removes y_n): the eye-space distance at which points count as behind.
  double near_distance(int step) const { return steps_[step].near; }

  // Step s's parameters (the last step, step_count() − 1, takes 3 → 2).
  double focal_length(int step) const { return steps_[step].focal_length; }
  double eye_distance(int step) const { return steps_[step].eye_distance; }

  // The chain stopped at 3-D, for exports whose viewer performs the last step 3 → 2 itself (glTF
  // viewers, POV-Ray's camera): every step but the last, overwriting `y` (dim() ≥ 3 values).
  // nullopt when the point is behind one of those eyes.
  std::optional<ProjectedPoint3> project_to_3d_in_place(std::span<double> y) const;

  // image2_from_view: nullopt when the point is behind an eye at some step.
  std::optional<ProjectedPoint> project(const Eigen::Ref<const Eigen::VectorXd>& view) const;
  // The same, overwriting `y` (dim() values) as scratch: no allocation, for the per-vertex loop.
  std::optional<ProjectedPoint> project_in_place(std::span<double> y) const;

  // project_in_place on every column of `block` (dim() × m view-space points): out[j] is column
  // j's image, nullopt when it is behind an eye. The same operations on each point as
  // project_in_place, so the same bits, but run step by step across all the points at once, on
  // their coordinates transposed into `rows` (scratch, m × (dim() + 3)): each operation runs
  // along contiguous values, with no chain of divisions from one step to the next of a point.
  void project_columns(const Eigen::Ref<const Eigen::MatrixXd>& block, Eigen::MatrixXd& rows,
                       std::span<std::optional<ProjectedPoint>> out) const;

  // An orthographic chain is affine in view space (eq. 15 without the division): image x and y
  // are f·y_1 and f·y_2, f the product of every step's focal length, and the depth is
  // Σ_s (f_<s·y_i(s) + d_s), f_<s the product of the focal lengths of the steps before s.
  // nullopt for a perspective or stereographic chain. Equal to project() up to rounding.
  std::optional<ImageDepthMap> orthographic_map() const;

  // The visible part of the view-space segment a–b: clipped at each step's near plane;
  // nullopt when nothing of it is in front of every eye. `scratch` holds 2·dim() values.
  std::optional<ProjectedSegment> project_segment(std::span<const double> a,
                                                  std::span<const double> b,
                                                  std::span<double> scratch) const;
  std::optional<ProjectedSegment> project_segment(const Eigen::VectorXd& a,
                                                  const Eigen::VectorXd& b) const;

  // The visible part of the view-space polygon whose `count` corners are the consecutive dim()
  // values of `corners`: clipped at each step's near plane w_i = near_i IN THAT STEP'S SPACE
  // (Sutherland–Hodgman against one plane; a perspective step maps a planar polygon in front of
  // the eye to a planar polygon, so clipping step by step is exact, as for segments), then
  // divided. Each clip corner's depth so far is interpolated with its coordinates. Writes the
  // image corners to `out` (cleared first; empty when nothing is in front of every eye).
  // `scratch` is reused between calls.
  void project_polygon(std::span<const double> corners, std::size_t count,
                       std::vector<double>& scratch, std::vector<ProjectedPoint>& out) const;

 private:
  struct Step {
    double focal_length;
    double eye_distance;
    double near;
  };
  // Stereographic: y (dim_ values) scaled onto the unit sphere; false for the origin.
  bool onto_sphere(double* y) const;
  // The index of y_i, the coordinate step s removes (step 0 removes y_n).
  int removed_axis(std::size_t s) const { return dim_ - 1 - static_cast<int>(s); }
  // Eq. 15 of step s on y[0 … i−1], given the eye-space distance w = y_i + d_i of the point.
  void divide(std::size_t s, double* y, double w) const;
  // The first `count` steps on y, in place (the one step loop of project_in_place and
  // project_to_3d_in_place): the depth they add, or nullopt when y is behind one of their eyes.
  std::optional<double> project_steps(std::span<double> y, std::size_t count) const;

  ProjectionKind kind_;
  bool perspective_;    // every step divides (perspective and stereographic)
  bool stereographic_;  // the first step starts on the unit sphere
  int dim_;
  std::vector<Step> steps_;  // steps_[0] removes y_n, the last removes y_3
};

}  // namespace ndr
