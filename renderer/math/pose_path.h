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
//
// Beyond the paper (scenes/README.md, Keys):
//  - A relative key (PoseKey::turn, relative_turn.h) says how much to turn: the segment ending at
//    it is R(x) = exp(x·L)·R_a and its pose is R_b = exp(L)·R_a, computed here from the pose
//    before it (accumulated, so keys after it start from there). Its own rotation is ignored.
//    The splines pass through the accumulated poses; a turn whose largest angle exceeds 90° is
//    first cut into ⌈largest/90°⌉ equal steps along exp(x·L) (extra keys), so that every step's
//    principal log, which the splines take, is that step of L and the full turns survive.
//  - Easing (PoseKey::ease, easing.h) remaps the segment parameter before eq. 13: x' = ease(x),
//    R(t) = R_{a→b}(x'θ)·R_a, translation (1 − x')·p_a + x'·p_b. A spline is evaluated at
//    t_a + x'·(t_b − t_a) of the key segment that holds t.
//  - Memory (pose_path_bytes): every key holds an n×n rotation, and so does what the path derives
//    from it — a geodesic segment's decomposition (RotationPower: its basis and rotating basis)
//    and its C; a spline's copies of the keys, its powers (three a Catmull-Rom segment, one a
//    B-spline's) and each segment's base. Measured (tests/math/pose_path_memory_test.cpp), the
//    peak while a path is built and after: about 4.5 n×n matrices and 640 bytes of headers and
//    heap blocks a key for the geodesic and the B-spline, 7.5 and 1 152 for Catmull-Rom. The
//    splines count the keys they pass through (spline_key_count): a turn of 10⁸° makes 1.1 M.
//    A path is limited to kMaxPathBytes, checked before its keys are made.
//  - A spin (PoseSpin) turns the whole path at constant angular velocity:
//    R(t) = exp((t / period)·S)·R_keys(t), in the world frame, like the keys; the translation is
//    not turned (the object spins about its own origin). It does not hold outside the keys.

#include <ndrender/math/easing.h>
#include <ndrender/math/pose.h>
#include <ndrender/math/relative_turn.h>
#include <ndrender/math/rotation_power.h>
#include <ndrender/math/rotation_spline.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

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
  Pose pose;        // the rotation is ignored (replaced by exp(L)·R_{k−1}) when `turn` is set
  // A relative key: the segment from the key before turns by exp(x·L) (not allowed on key 0).
  std::optional<RelativeTurn> turn{};
  Easing ease{};  // the timing of the segment that ends at this key
};

// A constant angular velocity over the whole animation: exp((t / period)·S) with S's angles in
// radians (a spin of k turns in a plane has the angle 2πk).
struct PoseSpin {
  RelativeTurn generator;
  double period = 1;  // > 0
};

// The least gap between the times of two keys that the readers of keys accept: 1e-9 relative to
// the larger time (absolute below 1). Closer keys cannot be told apart in any frame, and the
// splines divide by the gap (a gap of 5e-324 makes their tangents infinite).
inline bool keys_far_enough_apart(double previous, double next) {
  const double scale = std::max({1.0, std::abs(previous), std::abs(next)});
  return next - previous >= 1e-9 * scale;
}

// The model above, bytes: matrices·8n² + bytes per key (the splines' keys counted with the
// steps of the turns).
struct PathKeyCost {
  double matrices = 0, bytes = 0;
};
PathKeyCost path_key_cost(RotationInterpolation method);
inline constexpr double kMaxPathBytes = 0.5 * (1u << 30);  // 512 MiB a path
double pose_path_bytes(int n, double keys, RotationInterpolation method);
// The keys a spline passes through: each key, and each relative turn's largest angle / 90°
// rounded up, less one, steps more (the geodesic: keys.size()). Each turn's largest angle in
// radians, or 0 for an absolute key.
double spline_key_count(const std::vector<double>& turn_angles);
// "" when a path of `keys` keys in n-D fits kMaxPathBytes; else "… keys (about 1.2 GiB); the
// limit is 512 MiB a path".
std::string pose_path_size_problem(int n, double keys, RotationInterpolation method);

class PosePath {
 public:
  PosePath() = default;  // empty: at() returns the identity of dimension dim given there
  // Keys must have strictly increasing times and share one dimension; throws InputError if not.
  explicit PosePath(std::vector<PoseKey> keys,
                    RotationInterpolation method = RotationInterpolation::kGeodesic);
  // Adds a spin on top of the keys (replacing any before).
  void set_spin(PoseSpin spin);

  Pose at(double t, int dim_if_empty = 0) const;
  // The keys as given, with the poses of relative keys accumulated.
  const std::vector<PoseKey>& keys() const;
  RotationInterpolation method() const;
  const std::optional<PoseSpin>& spin() const { return spin_; }
  // The path's memory by the model above.
  double memory_bytes() const;

 private:
  // Geodesic segment k, between keys k and k+1: the decomposition of R_{k→k+1} (or the relative
  // key's turn) and C = R''_aᵀ · R_k, so that R(t) = R_k + D(x)·C (rotation_power.h) costs one
  // product.
  struct GeodesicSegment {
    std::optional<RotationPower> relative;  // absolute keys: R_{k→k+1}
    std::optional<RelativeTurn> turn;       // a relative key: L
    Eigen::MatrixXd basis_t_start;
  };
  Pose keyed_at(double t, int dim_if_empty) const;
  void accumulate_turns();
  std::vector<PoseKey> spline_keys() const;

  std::vector<PoseKey> keys_;
  RotationInterpolation method_ = RotationInterpolation::kGeodesic;
  std::vector<GeodesicSegment> segments_;  // kGeodesic
  std::optional<RotationSpline> spline_;   // kCatmullRom, kBSpline
  std::optional<PoseSpin> spin_;
};

}  // namespace ndr
