#include <gtest/gtest.h>
#include <ndrender/scene/plane_rotation.h>

#include <cmath>

namespace ndr {
namespace {

TEST(PlaneRotation, TurnsAxisITowardAxisJ) {
  const Eigen::MatrixXd r = plane_rotation_matrix(5, {1, 3, 30});
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(5);
  expected[1] = c;
  expected[3] = s;
  // 1e-15: one rounding of cos and sin.
  EXPECT_LT((r * Eigen::VectorXd::Unit(5, 1) - expected).norm(), 1e-15);
  EXPECT_LT((r.transpose() * r - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-15);
  EXPECT_EQ(r(0, 0), 1.0);
}

TEST(PlaneRotation, QuarterTurnsAreExact) {
  const Eigen::MatrixXd r = plane_rotation_matrix(4, {0, 3, 90});
  EXPECT_EQ(r(3, 0), 1.0);
  EXPECT_EQ(r(0, 3), -1.0);
  EXPECT_EQ(r(0, 0), 0.0);
  EXPECT_EQ(plane_rotation_matrix(4, {0, 3, -270}), r);
  EXPECT_EQ(plane_rotation_matrix(4, {0, 3, 450}), r);
}

TEST(PlaneRotation, ComposesInOrderFirstAppliedFirst) {
  // R = R₂·R₁ with R₁ = R_01(90°), R₂ = R_12(90°): e₀ → e₁ → e₂.
  const Eigen::MatrixXd r = compose_plane_rotations(3, {{0, 1, 90}, {1, 2, 90}});
  EXPECT_EQ(r * Eigen::Vector3d(1, 0, 0), Eigen::VectorXd(Eigen::Vector3d(0, 0, 1)));
  // The other order sends e₀ to e₁ only (R_12 first leaves e₀ alone).
  const Eigen::MatrixXd q = compose_plane_rotations(3, {{1, 2, 90}, {0, 1, 90}});
  EXPECT_EQ(q * Eigen::Vector3d(1, 0, 0), Eigen::VectorXd(Eigen::Vector3d(0, 1, 0)));
}

}  // namespace
}  // namespace ndr
