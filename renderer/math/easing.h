#pragma once
// Easing: the timing of one key segment, a map of the segment's parameter x ∈ [0, 1] onto itself
// that is applied before the paper's eq. 13 (R(x) = R_{a→b}(x'θ)·R_a with x' = ease(x)), so the
// path stays the geodesic (or the spline) and only its speed along the path changes. Every easing
// has ease(0) = 0 and ease(1) = 1; outside [0, 1] the path holds, so x is clamped.
//
//   linear        x
//   smooth        6x⁵ − 15x⁴ + 10x³ (smootherstep: zero velocity and acceleration at both keys)
//   ease-in, ease-out, ease-in-out, and cubic-bezier(x1, y1, x2, y2): CSS Easing Functions
//   Level 1 §2.2: the cubic Bézier from (0, 0) to (1, 1) with control points (x1, y1), (x2, y2),
//   x1, x2 ∈ [0, 1] (so x(s) is monotone and y is a function of x); ease-in is (0.42, 0, 1, 1),
//   ease-out (0, 0, 0.58, 1), ease-in-out (0.42, 0, 0.58, 1). y1, y2 may leave [0, 1]
//   (overshoot). ease(x) = y(s) with x(s) = x, s found by Newton steps safeguarded by bisection to
//   1e-14 in x.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

class Easing {
 public:
  enum class Kind { kLinear, kSmooth, kCubicBezier };

  Easing() = default;  // linear
  static Easing smooth();
  // Requires 0 ≤ x1, x2 ≤ 1 and finite y1, y2 (a debug check; parse callers check them).
  static Easing cubic_bezier(double x1, double y1, double x2, double y2);

  // "linear", "smooth", "ease-in", "ease-out", "ease-in-out" ↔ an easing; nullopt for any other.
  static std::optional<Easing> from_name(const std::string& name);
  static const std::vector<std::string>& names();

  // ease(x), with x clamped to [0, 1].
  double operator()(double x) const;
  Kind kind() const { return kind_; }
  // The Bézier's inner control points (x1, y1, x2, y2); (0, 0, 1, 1) for the other kinds.
  std::array<double, 4> control_points() const { return {x1_, y1_, x2_, y2_}; }

 private:
  Kind kind_ = Kind::kLinear;
  double x1_ = 0, y1_ = 0, x2_ = 1, y2_ = 1;
};

}  // namespace ndr
