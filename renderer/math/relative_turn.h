#pragma once
// RelativeTurn: the one-parameter subgroup x ↦ exp(x·L) of SO(n) for a skew-symmetric generator L
// with angles of any size, for keys that say how much to turn rather than where to end up.
//
// A relative key "turn": [[i₁, j₁, θ₁], …] means L = Σ_k θ_k·L_{i_k j_k}, where L_ij is the
// generator of the plane rotation R_ij (plane_rotation.h: L e_i = e_j, L e_j = −e_i), and the
// segment from key a to key b is
//   R(x) = exp(x·L)·R_a,   R_b = exp(L)·R_a,
// the form of the paper's eq. 13 with L given instead of taken as log(R_b R_aᵀ). The principal log
// has angles in (−π, π], so the geodesic between two poses can never turn a plane by more than a
// half-turn; L keeps its angles, so several full turns survive.
//
// L is decomposed once as L = Σ_j ω_j (b_{2j+1} b_{2j}ᵀ − b_{2j} b_{2j+1}ᵀ) over orthonormal
// planes (b_{2j}, b_{2j+1}), and exp(x·L) = I + D(x)·Bᵀ with D(x) = B·(blockdiag R₂(xω_j) − I),
// the same low-rank form as RotationPower (eq. 8), exact at x = 0.
//
// Disjoint planes (no axis shared between different planes; the same plane listed twice adds its
// angles, [j, i, θ] is [i, j, −θ]): the planes are the coordinate planes themselves, so exp(x·L) is
// exactly the product of the plane rotations R_ij(x·θ), in any order. Planes that share an axis:
// the generators are added before the exponential, so the motion is the single one-parameter
// subgroup of L = Σθ_k L_k, found from the real Schur form of L. It is then not the product of the
// plane rotations: [[0, 1, θ], [1, 2, θ]] turns one plane, spanned by e₁ and (e₂ − e₀)/√2, by √2·θ
// (and fixes (e₀ + e₂)/√2), where R₁₂(θ)·R₀₁(θ) is another rotation.

#include <Eigen/Dense>
#include <vector>

namespace ndr {

// One plane of a relative turn: [i, j, θ] with θ in radians (any size).
struct TurnPlane {
  int i = 0, j = 1;
  double radians = 0;
};

class RelativeTurn {
 public:
  RelativeTurn() = default;  // 0-D; use the constructors below
  // L = Σ θ_k L_{i_k j_k} in n dimensions. Requires 0 ≤ i, j < n and i ≠ j (a debug check).
  RelativeTurn(int n, const std::vector<TurnPlane>& planes);
  // From a skew-symmetric generator (to 1e-12 of its largest entry, a debug check).
  explicit RelativeTurn(const Eigen::MatrixXd& generator);
  // From planes already known: `basis` n × 2p with orthonormal columns, plane k spanned by columns
  // 2k and 2k + 1 and turned from the first towards the second by angles(k) radians.
  RelativeTurn(Eigen::MatrixXd basis, Eigen::VectorXd angles);

  int dim() const { return n_; }
  // The generator L.
  const Eigen::MatrixXd& generator() const { return generator_; }
  // The planes' basis B (n × 2p) and angles ω (p, radians, any size, ≠ 0).
  const Eigen::MatrixXd& basis() const { return basis_; }
  const Eigen::MatrixXd& basis_transposed() const { return basis_t_; }
  const Eigen::VectorXd& angles() const { return angles_; }
  // The largest |ω_j| (0 for no turn).
  double largest_angle() const;

  // exp(x·L).
  Eigen::MatrixXd at(double x) const;
  // D(x) = B·(blockdiag R₂(xω_j) − I), n × 2p, so that exp(x·L)·A = A + D(x)·(Bᵀ·A).
  Eigen::MatrixXd delta(double x) const;

 private:
  void decompose_by_schur();

  int n_ = 0;
  Eigen::MatrixXd generator_;
  Eigen::MatrixXd basis_, basis_t_;
  Eigen::VectorXd angles_;
};

}  // namespace ndr
