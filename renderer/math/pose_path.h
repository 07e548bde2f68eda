#pragma once
// PosePath: a pose as a function of time, through any number of keys.
//
// Geodesic (the paper's method): between keys a and b, with x = (t − t_a)/(t_b − t_a),
//   R(t) = R_{a→b}(xθ) · R_a,  R_{a→b} = R_b R_aᵀ   (eq. 13),  translation linear.
// Every time is evaluated in closed form from the keys, never accumulated. Before the first key
// and after the last, the pose holds.
//
// Catmull-Rom (C¹, through the keys) and B-spline (C², approximating, but through the first and
// last key): math/rotation_spline.h; translation follows the matching Euclidean scheme. With two
// keys every method gives the geodesic.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "math/pose.h"
#include "math/rotation_power.h"
#include "math/rotation_spline.h"

namespace ndr {

enum class RotationInterpolation {
  kGeodesic,    // piecewise geodesic, eq. 13 (the paper)
  kCatmullRom,  // C¹ interpolating spline in SO(n)
  kBSpline,     // C² approximating cumulative cubic B-spline
};

// "geodesic", "catmull-rom", "bspline" ↔ the enum. parse_… returns nullopt for any other name.
std::optional<RotationInterpolation> parse_rotation_interpolation(const std::string& name);
std::string to_string(RotationInterpolation method);

struct PoseKey {
  double time = 0;  // in frames for scenes; any unit for the CLI
  Pose pose;
};

// The least gap between the times of two keys that the readers of keys accept: 1e-9 relative to
// the larger time (absolute below 1). Closer keys cannot be told apart in any frame, and the
// splines divide by the gap (a gap of 5e-324 makes their tangents infinite).
inline bool keys_far_enough_apart(double previous, double next) {
  const double scale = std::max({1.0, std::abs(previous), std::abs(next)});
  return next - previous >= 1e-9 * scale;
}

class PosePath {
 public:
  PosePath() = default;  // empty: at() returns the identity of dimension dim given there
  // Keys must have strictly increasing times and share one dimension; throws InputError if not.
  explicit PosePath(std::vector<PoseKey> keys,
                    RotationInterpolation method = RotationInterpolation::kGeodesic);

  Pose at(double t, int dim_if_empty = 0) const;
  const std::vector<PoseKey>& keys() const;
  RotationInterpolation method() const;

 private:
  // Geodesic segment k, between keys k and k+1: the decomposition of R_{k→k+1} and
  // C = R''_aᵀ · R_k, so that R(t) = R_k + D(x)·C (rotation_power.h) costs one product.
  struct GeodesicSegment {
    RotationPower relative;
    Eigen::MatrixXd basis_t_start;
  };

  std::vector<PoseKey> keys_;
  RotationInterpolation method_ = RotationInterpolation::kGeodesic;
  std::vector<GeodesicSegment> segments_;  // kGeodesic
  std::optional<RotationSpline> spline_;   // kCatmullRom, kBSpline
};

}  // namespace ndr
