#pragma once
// PlaneGeodesic: the geodesic of the Grassmann manifold between two d-planes of Rⁿ, without
// within-plane spin (Buja, Cook, Asimov and Hurley 2005, "Computational methods for
// high-dimensional rotations in data visualization"; maths notes §11).
//
// The planes are given by orthonormal frames Fa, Fz (n × d). With the SVD Faᵀ Fz = U·diag(σ)·Vᵀ,
// the principal directions are Ga = Fa·U and Gz = Fz·V (Gaᵀ Gz = diag σ), and the principal angles
// are τᵢ = arccos σᵢ ∈ [0, π/2]. The residual W = Gz − Ga·diag(σ) = (I − Fa Faᵀ)·Gz has orthogonal
// columns of norms sin τᵢ; τᵢ = atan2(‖Wᵢ‖, σᵢ) (accurate at small angles) and G⊥ᵢ = Wᵢ/‖Wᵢ‖.
// The 2d vectors Gaᵢ, G⊥ᵢ are orthonormal, and the path turns each Gaᵢ towards G⊥ᵢ:
//   G(x) = Ga·diag(cos xτ) + G⊥·diag(sin xτ),   F(x) = G(x)·Uᵀ,
// so F(0) = Fa and F(1) spans Fz's plane (F(1) = Fz·V·Uᵀ, the target plane in the frame the path
// arrives with, not necessarily Fz itself). F(x)ᵀ F′(x) = 0: the picture does not spin within the
// plane. The path's length is ‖τ‖ = √Σ τᵢ² (the geodesic distance of the Grassmann manifold, with
// which tourr's geodesic_path times a tour), and it moves at the constant speed ‖τ‖ in x.
//
// The same motion as a rotation of Rⁿ: Q(x) turns each plane (Gaᵢ, G⊥ᵢ) by xτᵢ and fixes the
// complement of span(Fa, Fz), so Q(x)·Fa = F(x); turn() is its generator. An angle below 10⁻¹²
// counts as 0 (the planes share that direction, which then stays).

#include <ndrender/math/relative_turn.h>

#include <Eigen/Dense>

namespace ndr {

class PlaneGeodesic {
 public:
  // Fa, Fz: n × d with orthonormal columns (to rounding), 1 ≤ d ≤ n.
  PlaneGeodesic(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to);

  // The principal angles τ (d, radians, in [0, π/2]), smallest first (σ from the SVD descends).
  const Eigen::VectorXd& angles() const { return angles_; }
  // ‖τ‖, the geodesic distance between the planes.
  double length() const { return angles_.norm(); }
  // F(x) (n × d); x = 0 gives Fa, x = 1 a frame of Fz's plane.
  Eigen::MatrixXd frame(double x) const;
  // The generator of Q(x) = exp(x·L): planes (Gaᵢ, G⊥ᵢ), angles τᵢ (the zero ones left out).
  RelativeTurn turn() const;

 private:
  Eigen::MatrixXd u_;       // d × d
  Eigen::MatrixXd ga_;      // n × d
  Eigen::MatrixXd gperp_;   // n × d (columns of zero angle: 0)
  Eigen::VectorXd angles_;  // d
};

// The principal angles between the planes of two frames (n × d each), smallest first.
Eigen::VectorXd principal_angles(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace ndr
