#pragma once
// Pose: the placement of an n-D object frame in the world frame: world = rotation · p +
// translation.

#include <Eigen/Dense>

namespace ndr {

struct Pose {
  Eigen::MatrixXd rotation;     // n×n, in SO(n)
  Eigen::VectorXd translation;  // n

  static Pose identity(int n) {
    return {Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Zero(n)};
  }
};

}  // namespace ndr
