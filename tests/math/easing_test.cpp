// Tests of Easing (math/easing.h): each timing curve against its closed form.
#include <gtest/gtest.h>
#include <ndrender/math/easing.h>

#include <cmath>

namespace ndr {
namespace {

// The cubic Bézier y(s) with x(s) = s, for control x's 1/3 and 2/3: then ease(x) = y(x) exactly.
double bezier_with_linear_x(double x, double y1, double y2) {
  const double r = 1 - x;
  return 3 * r * r * x * y1 + 3 * r * x * x * y2 + x * x * x;
}

TEST(Easing, EndsAreFixedAndInputIsClamped) {
  for (const std::string& name : Easing::names()) {
    const Easing e = *Easing::from_name(name);
    EXPECT_EQ(e(0.0), 0.0) << name;
    // The Bézier solve stops within 1e-14 in x; y then is within a few times that.
    EXPECT_NEAR(e(1.0), 1.0, 1e-13) << name;
    EXPECT_EQ(e(-3.0), e(0.0)) << name;
    EXPECT_EQ(e(7.0), e(1.0)) << name;
  }
  EXPECT_FALSE(Easing::from_name("bounce").has_value());
}

TEST(Easing, LinearAndSmoothMatchTheirPolynomials) {
  const Easing linear;
  const Easing smooth = Easing::smooth();
  for (int k = 0; k <= 100; ++k) {
    const double x = k / 100.0;
    EXPECT_EQ(linear(x), x);
    // 6x⁵ − 15x⁴ + 10x³, evaluated in another order: rounding of terms up to 15, a few ulps.
    EXPECT_NEAR(smooth(x), 6 * std::pow(x, 5) - 15 * std::pow(x, 4) + 10 * std::pow(x, 3), 1e-14);
  }
  // Zero velocity at both keys: a central difference there is O(h²) of a zero slope.
  const double h = 1e-4;
  EXPECT_LT(smooth(h) / h, 1e-7);
  EXPECT_LT((1 - smooth(1 - h)) / h, 1e-7);
  EXPECT_DOUBLE_EQ(smooth(0.5), 0.5);
}

TEST(Easing, CubicBezierWithThirdsIsItsYPolynomial) {
  // x1 = 1/3, x2 = 2/3 makes x(s) = s, so ease(x) = y(x): with y1 = 0, y2 = 1 that is
  // 3x² − 2x³ (smoothstep), and with y's outside 0 … 1 it overshoots.
  for (const auto& [y1, y2] :
       {std::pair{0.0, 1.0}, std::pair{-0.5, 1.6}, std::pair{1.0 / 3, 2.0 / 3}}) {
    const Easing e = Easing::cubic_bezier(1.0 / 3, y1, 2.0 / 3, y2);
    for (int k = 0; k <= 64; ++k) {
      const double x = k / 64.0;
      // The solve stops within 1e-14 in x; the slope of y is at most ~5 here.
      EXPECT_NEAR(e(x), bezier_with_linear_x(x, y1, y2), 1e-13) << y1 << " " << y2 << " " << x;
    }
  }
  const Easing step = Easing::cubic_bezier(1.0 / 3, 0, 2.0 / 3, 1);
  EXPECT_NEAR(step(0.25), 3 * 0.0625 - 2 * 0.015625, 1e-13);
}

TEST(Easing, CssNamedCurvesSolveTheirBezier) {
  // For CSS's ease-in (0.42, 0, 1, 1) and friends: ease(x(s)) = y(s) at many s, which checks the
  // inversion of x(s) including the flat ends where x'(s) = 0.
  struct Curve {
    const char* name;
    double x1, y1, x2, y2;
  };
  for (const Curve& c : {Curve{"ease-in", 0.42, 0, 1, 1}, Curve{"ease-out", 0, 0, 0.58, 1},
                         Curve{"ease-in-out", 0.42, 0, 0.58, 1}}) {
    const Easing e = *Easing::from_name(c.name);
    for (int k = 0; k <= 200; ++k) {
      const double s = k / 200.0;
      const double x = bezier_with_linear_x(s, c.x1, c.x2);
      const double y = bezier_with_linear_x(s, c.y1, c.y2);
      // Within 1e-14 in x; where x'(s) → 0 the same x holds a range of s, and y's change over it
      // is bounded by |y'/x'|·1e-14, below 1e-9 away from a flat end of both.
      EXPECT_NEAR(e(x), y, 1e-9) << c.name << " s=" << s;
    }
  }
  // ease-in starts slowly and ease-out fast: below and above the diagonal.
  EXPECT_LT((*Easing::from_name("ease-in"))(0.3), 0.3);
  EXPECT_GT((*Easing::from_name("ease-out"))(0.3), 0.3);
  EXPECT_NEAR((*Easing::from_name("ease-in-out"))(0.5), 0.5, 1e-13);  // symmetric curve
}

}  // namespace
}  // namespace ndr
