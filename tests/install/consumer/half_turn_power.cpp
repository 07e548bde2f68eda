// R^x of a rotation in SO(4) through the installed library (eq. 8): R^½·R^½ must give R back, and
// R^½ must be a rotation. Prints "ok" and exits 0, or says what failed and exits 1.
#include <ndrender/math/rotation_check.h>
#include <ndrender/math/rotation_power.h>

#include <cmath>
#include <cstdio>
#include <numbers>

int main() {
  // 90° in the (x₁, x₂) plane and 60° in (x₃, x₄).
  const double a = std::numbers::pi / 2, b = std::numbers::pi / 3;
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(4, 4);
  r(0, 0) = std::cos(a), r(0, 1) = -std::sin(a), r(1, 0) = std::sin(a), r(1, 1) = std::cos(a);
  r(2, 2) = std::cos(b), r(2, 3) = -std::sin(b), r(3, 2) = std::sin(b), r(3, 3) = std::cos(b);
  const ndr::RotationPower power(r);
  const Eigen::MatrixXd half = power.power(0.5);
  // 1e-12: a product of two 4 × 4 rotations computed to double precision.
  const double error = (half * half - r).cwiseAbs().maxCoeff();
  if (!(error < 1e-12)) {
    std::printf("R^0.5 R^0.5 differs from R by %g\n", error);
    return 1;
  }
  ndr::check_rotation(half);  // throws RotationError if R^0.5 is not in SO(4)
  std::printf("ok: R^0.5 R^0.5 = R within %.1e\n", error);
  return 0;
}
