#pragma once
// PlaneRotation: the rotation R_ij(θ) of n-D space in the plane of axes i and j, turning e_i
// toward e_j (R e_i = cos θ e_i + sin θ e_j, R e_j = −sin θ e_i + cos θ e_j, other axes fixed) —
// the blocks R₂(θ) of the paper's eq. 9 placed in the plane (e_i, e_j).
//
// A scene key's list [[i₁, j₁, θ₁], …, [i_k, j_k, θ_k]] is composed in order: the first rotation
// is applied first, R = R_k ⋯ R₂ R₁ (each new rotation multiplies from the left).

#include <Eigen/Dense>
#include <vector>

namespace ndr {

struct PlaneRotation {
  int i = 0, j = 1;  // 0 ≤ i, j < n, i ≠ j
  double degrees = 0;
};

Eigen::MatrixXd plane_rotation_matrix(int n, const PlaneRotation& r);
Eigen::MatrixXd compose_plane_rotations(int n, const std::vector<PlaneRotation>& rotations);

}  // namespace ndr
