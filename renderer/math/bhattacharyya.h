#pragma once
// The Bhattacharyya distance between two n-D normal distributions (method.md §5, the measure of
// the paper's experiment §4.2):
//
//   D_B = ⅛ Δμᵀ Σ̄⁻¹ Δμ + ½ ln( det Σ̄ / √(det Σ₀ det Σ₁) ),   Σ̄ = (Σ₀ + Σ₁)/2,  Δμ = μ₁ − μ₀.
//
// It is 0 exactly when the two are equal, symmetric in its arguments, and invariant under any
// affine change of coordinates applied to both.

#include <ndrender/math/gaussian.h>

namespace ndr {

// Throws InputError if either is not a valid Gaussian (check_gaussian) or their dimensions differ.
// The determinants are taken as log-determinants from Cholesky factors, so the distance stays
// accurate in high dimensions where det Σ itself under- or overflows.
double bhattacharyya_distance(const Gaussian& g0, const Gaussian& g1);

}  // namespace ndr
