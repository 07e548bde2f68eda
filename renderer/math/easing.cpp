// Easing: the timing curves of easing.h.
#include <ndrender/core/error.h>
#include <ndrender/math/easing.h>

#include <algorithm>
#include <cmath>

namespace ndr {
namespace {

// One coordinate of the cubic Bézier from 0 to 1 with inner control values p1, p2 (Bernstein form):
// B(s) = 3(1−s)²s·p1 + 3(1−s)s²·p2 + s³, and its derivative.
double bezier(double s, double p1, double p2) {
  const double r = 1 - s;
  return 3 * r * r * s * p1 + 3 * r * s * s * p2 + s * s * s;
}
double bezier_slope(double s, double p1, double p2) {
  const double r = 1 - s;
  return 3 * r * r * p1 + 6 * r * s * (p2 - p1) + 3 * s * s * (1 - p2);
}

}  // namespace

Easing Easing::smooth() {
  Easing e;
  e.kind_ = Kind::kSmooth;
  return e;
}

Easing Easing::cubic_bezier(double x1, double y1, double x2, double y2) {
  NDR_DCHECK(x1 >= 0 && x1 <= 1 && x2 >= 0 && x2 <= 1 && std::isfinite(y1) && std::isfinite(y2));
  Easing e;
  e.kind_ = Kind::kCubicBezier;
  e.x1_ = x1;
  e.y1_ = y1;
  e.x2_ = x2;
  e.y2_ = y2;
  return e;
}

std::optional<Easing> Easing::from_name(const std::string& name) {
  if (name == "linear") return Easing();
  if (name == "smooth") return smooth();
  // CSS Easing Functions Level 1, §2.2.1: the named cubic Bézier easings.
  if (name == "ease-in") return cubic_bezier(0.42, 0, 1, 1);
  if (name == "ease-out") return cubic_bezier(0, 0, 0.58, 1);
  if (name == "ease-in-out") return cubic_bezier(0.42, 0, 0.58, 1);
  return std::nullopt;
}

const std::vector<std::string>& Easing::names() {
  static const std::vector<std::string> kNames = {"linear", "smooth", "ease-in", "ease-out",
                                                  "ease-in-out"};
  return kNames;
}

double Easing::operator()(double x) const {
  x = std::clamp(x, 0.0, 1.0);
  switch (kind_) {
    case Kind::kLinear:
      return x;
    case Kind::kSmooth:
      return x * x * x * (x * (6 * x - 15) + 10);
    case Kind::kCubicBezier:
      break;
  }
  // Solve x(s) = x for s ∈ [0, 1]: x(s) is non-decreasing because x1, x2 ∈ [0, 1]. Newton from
  // s = x, kept inside a bracket that bisection shrinks whenever a Newton step would leave it or
  // the slope vanishes (x1 = 0 or x2 = 1 make x'(s) zero at an end).
  double lo = 0, hi = 1, s = x;
  for (int i = 0; i < 100; ++i) {
    const double fx = bezier(s, x1_, x2_) - x;
    if (std::abs(fx) <= 1e-14) break;
    if (fx < 0)
      lo = s;
    else
      hi = s;
    const double slope = bezier_slope(s, x1_, x2_);
    const double next = slope > 0 ? s - fx / slope : -1;
    s = next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  return bezier(s, y1_, y2_);
}

}  // namespace ndr
