#pragma once
// RotationSpline: smooth pose curves through three or more keys in SO(n) × ℝⁿ (the
// paper's §5 future work), built on RotationPower's log and powers (eqs. 3, 8).
//
// Both schemes are cumulative products of scaled exponentials in the world frame, the form of the
// paper's eq. 13 (R(t) = exp(x·L)·R_a with L = log(R_b R_aᵀ)) extended to three factors:
//   R(t) = exp(β₃(t)·Ω₃) · exp(β₂(t)·Ω₂) · exp(β₁(t)·Ω₁) · R_base,
// where each exp(β·Ω) is a power of a decomposed rotation, so every log (and the half-turn rule) is
// that of RotationPower. Translation follows the same weights in ℝⁿ:
//   p(t) = p_base + β₁·d₁ + β₂·d₂ + β₃·d₃.
//
// kCatmullRom (C¹, interpolating): a cubic Bézier per segment [t_i, t_{i+1}] in the cumulative
// form (Kim, Kim and Shin 1995), base R_i, with Bernstein cumulative weights
// β₁ = 1 − (1−x)³, β₂ = 3x² − 2x³, β₃ = x³. The world angular velocity at key i is the
// non-uniform Catmull-Rom tangent
//   v_i = (log(R_{i+1}R_iᵀ) + log(R_i R_{i−1}ᵀ)) / (t_{i+1} − t_{i−1}),
// one-sided at the ends (v_0 = log(R_1R_0ᵀ)/(t_1 − t_0)). With Δ = t_{i+1} − t_i:
//   Ω₁ = v_i·Δ/3,  Ω₃ = v_{i+1}·Δ/3,  Ω₂ = log(exp(−Ω₃)R_{i+1} · (exp(Ω₁)R_i)ᵀ).
// The curve passes through every key with velocity v_i from both sides.
//
// kBSpline (C², approximating): the cumulative cubic B-spline with the keys as control points and
// knots at the key times (non-uniform allowed), Ω_j = log(R_j R_{j−1}ᵀ), β_k the cumulative sums of
// the B-spline basis functions. Two phantom control points, one beyond each end, lie on the end
// geodesics (their Ω is a multiple of the end segment's log), placed so that the curve starts at
// the first key and ends at the last; the phantom knots repeat the end intervals.
//
// With two keys both schemes reduce exactly to the geodesic of eq. 13 (same path, same timing).

#include <ndrender/math/pose.h>
#include <ndrender/math/rotation_power.h>

#include <array>
#include <vector>

namespace ndr {

class RotationSpline {
 public:
  enum class Kind { kCatmullRom, kBSpline };

  // At least two keys with strictly increasing times and one dimension (checked by PosePath).
  RotationSpline(Kind kind, const std::vector<double>& times, const std::vector<Pose>& poses);

  // The pose at t ∈ [t_0, t_{K−1}] (t is clamped to that range).
  Pose at(double t) const;

 private:
  // exp(β·Ω) for one factor: power scale·β of a stored decomposition.
  struct Factor {
    int power = 0;  // index into powers_
    double scale = 1;
    Eigen::VectorXd difference;  // the matching translation difference d
  };
  struct Segment {
    Eigen::MatrixXd base;  // R_base
    Eigen::VectorXd base_translation;
    std::array<Factor, 3> factors;
    std::array<double, 6> knots{};  // B-spline: t_{i−2} … t_{i+3}; Catmull-Rom: t_i, t_{i+1}
  };

  // The two constructions (the maths above): one Bézier segment per key interval, or the
  // B-spline's segments with their phantom end points.
  void build_catmull_rom(const std::vector<Pose>& poses);
  void build_bspline(const std::vector<Pose>& poses);
  std::array<double, 3> weights(const Segment& s, double t) const;

  Kind kind_;
  std::vector<double> times_;
  std::vector<RotationPower> powers_;
  std::vector<Segment> segments_;
};

}  // namespace ndr
