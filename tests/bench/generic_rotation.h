#pragma once
// generic_rotation(n): the fixed rotation the render benchmarks pose their n-cubes with, a product
// of n plane rotations (x_k, x_{k+3 mod n}) by 17° + 11°·k, so that no edge is axis-aligned and
// the picture is the same in every run.

#include <Eigen/Dense>
#include <cmath>

namespace ndr::bench {

inline Eigen::MatrixXd generic_rotation(int n) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n, n);
  for (int k = 0; k < n; ++k) {
    const int i = k, j = (k + 3) % n;
    const double a = (17.0 + 11.0 * k) * M_PI / 180.0;
    Eigen::MatrixXd g = Eigen::MatrixXd::Identity(n, n);
    g(i, i) = g(j, j) = std::cos(a);
    g(i, j) = -std::sin(a);
    g(j, i) = std::sin(a);
    r = g * r;
  }
  return r;
}

}  // namespace ndr::bench
