#pragma once
// GaussianInterpolation: N_x between N₀ and N₁ for any real x.
//
//  kPaper  (eqs. 16-19): eigenvectors matched by descending eigenvalue, signs by method.md §4,
//          μ linear, √λ linear, axes along the SO(n) geodesic E_x = R₀→₁(xθ)·E₀.
//  kLinear (eq. 20, the paper's "Method 1"): Σ_x = (1−x)Σ₀ + xΣ₁, μ linear.
// Issue 5 adds further methods to the enum.
//
// IMPLEMENTATION OWNER: Gaussian work (issue 2, extended by issue 5).

#include <string>
#include <vector>

#include "math/gaussian.h"

namespace ndr {

enum class GaussianMethod { kPaper, kLinear };

// Parses "paper" / "linear" (and the names issue 5 adds); throws InputError listing the names.
GaussianMethod parse_gaussian_method(const std::string& name);
std::string to_string(GaussianMethod method);
std::vector<std::string> gaussian_method_names();

class GaussianInterpolation {
 public:
  // Throws InputError if the two are of different dimensions or not symmetric positive definite.
  GaussianInterpolation(const Gaussian& g0, const Gaussian& g1, GaussianMethod method);

  Gaussian at(double x) const;
  GaussianFrame frame_at(double x) const;  // the drawable principal frame of at(x)
};

// The principal frame of one Gaussian (eigen-decomposition, descending, det E = +1).
GaussianFrame principal_frame(const Gaussian& g);

// Bhattacharyya distance (method.md §5):
//   D_B = ⅛ Δμᵀ Σ̄⁻¹ Δμ + ½ ln( det Σ̄ / √(det Σ₀ det Σ₁) ),  Σ̄ = (Σ₀ + Σ₁)/2.
double bhattacharyya_distance(const Gaussian& g0, const Gaussian& g1);

}  // namespace ndr
