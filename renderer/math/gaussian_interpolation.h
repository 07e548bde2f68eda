#pragma once
// GaussianInterpolation: N_x between N₀ and N₁ for any real x (x = 0 gives N₀, x = 1 gives N₁).
// In every method the mean moves linearly, μ_x = (1−x)μ₀ + xμ₁ (eq. 16); they differ in Σ_x:
//
//  kPaper  (eqs. 16-19): eigenvectors matched by descending eigenvalue, signs by method.md §4,
//          √λ linear (eq. 17), axes along the SO(n) geodesic E_x = R₀→₁(xθ)·E₀ (eq. 18),
//          Σ_x = E_x Λ_x E_xᵀ (eq. 19).
//  kLinear (eq. 20, the paper's "Method 1"): Σ_x = (1−x)Σ₀ + xΣ₁.
//  kLogEuclidean:     Σ_x = exp((1−x) log Σ₀ + x log Σ₁).
//  kAffineInvariant:  Σ_x = Σ₀^½ (Σ₀^-½ Σ₁ Σ₀^-½)^x Σ₀^½, the geodesic of the metric
//                     ‖Σ^-½ dΣ Σ^-½‖_F (Σ_½ is the matrix geometric mean Σ₀ # Σ₁).
//  kBuresWasserstein: the optimal-transport (2-Wasserstein) geodesic: with the transport map
//                     T = Σ₀^-½ (Σ₀^½ Σ₁ Σ₀^½)^½ Σ₀^-½ (T Σ₀ T = Σ₁),
//                     Σ_x = ((1−x)I + xT) Σ₀ ((1−x)I + xT).
//  kPaperMatched: the paper's method with the improved matching the paper asks for (its §5):
//          the eigenvector assignment maximising Σ|e₀ᵢ·e₁π(i)| (Hungarian algorithm, ties broken
//          towards the eigenvalue order, see match_eigenvectors), then the sign rule of
//          method.md §4, then eqs. 16-19.

#include <ndrender/math/bhattacharyya.h>
#include <ndrender/math/gaussian.h>
#include <ndrender/math/rotation_power.h>

#include <optional>
#include <string>
#include <vector>

namespace ndr {

enum class GaussianMethod {
  kPaper,
  kLinear,
  kLogEuclidean,
  kAffineInvariant,
  kBuresWasserstein,
  kPaperMatched,
};

// Parses "paper", "linear", "log-euclidean", "affine-invariant", "bures-wasserstein",
// "paper-matched"; throws InputError listing the names.
GaussianMethod parse_gaussian_method(const std::string& name);
std::string to_string(GaussianMethod method);
// The name in plots and tables: "paper (eqs. 16-19)", "linear (eq. 20)", "log-Euclidean", …
std::string display_name(GaussianMethod method);
std::vector<std::string> gaussian_method_names();    // in enum order
std::vector<GaussianMethod> all_gaussian_methods();  // in enum order
// kPaper and kPaperMatched: the methods that move Σ = E Λ Eᵀ by its axes E (eqs. 16-19), and so
// the only ones a spline through the keys' axes can follow (GaussianPath).
bool follows_axes(GaussianMethod method);

// How the paper's method pairs the axes of N₀ and N₁ (kPaper, kPaperMatched).
struct EigenMatching {
  std::vector<int> permutation;  // axis i of N₀ is matched with axis permutation[i] of N₁
  Eigen::VectorXd signs;         // sᵢ ∈ {+1, −1}, applied to the matched axes of N₁
  Eigen::MatrixXd axes0;         // E₀ (principal frame of N₀, descending), det +1
  Eigen::MatrixXd axes1;         // E₁·P·S: column i is sᵢ·e₁π(i), det +1
  Eigen::VectorXd lengths0;      // √λ₀ᵢ
  Eigen::VectorXd lengths1;      // √λ₁π(i)
};

// method.md §4: sᵢ = sign(dᵢ) (an exact 0 counts as +): no flip at an angle below π/2. If then
// det_sign·Πsᵢ = −1, where det_sign is the sign of det(E₁ P E₀ᵀ) before the flips, the pair with
// the smallest |dᵢ| is flipped back (the last such pair on a tie), so that R₀→₁ = E₁PS E₀ᵀ has
// det +1. This maximises Σ sᵢ dᵢ under that constraint.
Eigen::VectorXd eigenvector_signs(const Eigen::VectorXd& dots, double det_sign);

// The assignment π maximising Σᵢ |dots(i, π(i))| (square matrix, rows and columns in descending
// eigenvalue order). Ties go to the eigenvalue order: the objective charges kMatchTieBreak for
// every pair off the diagonal, so among assignments whose totals agree to that margin the one
// with fewest displaced pairs wins, and the identity wins outright. O(n³), Hungarian algorithm.
inline constexpr double kMatchTieBreak = 1e-10;
std::vector<int> match_eigenvectors(const Eigen::MatrixXd& dots);

// Pairs the axes of frame f0 with those of the principal frame f1 (method.md §4): by the order of
// the columns (kPaper: both descending) or by match_eigenvectors (by_assignment, kPaperMatched),
// then eigenvector_signs. f0.axes must have det +1; f0 need not be a principal frame, which lets
// a path through several keys chain the matched frames (GaussianPath's splines).
EigenMatching match_frames(const GaussianFrame& f0, const GaussianFrame& f1, bool by_assignment);

// Throws InputError unless g, the value of an interpolation (`what`, e.g. "the linear
// interpolation") at parameter = value (e.g. "x = 3"), is a Gaussian: every entry finite, the
// covariance positive definite and not numerically singular (check_gaussian's rule). The message
// ends in `hint`, how that can happen. Beyond [0, 1] eq. 20's (1−x)Σ₀ + xΣ₁ loses positive
// definiteness, an axis length (1−x)√λ₀ + x√λ₁ of eq. 17 can pass through 0, and (1−x)I + xT of
// Bures–Wasserstein can become singular.
void check_interpolated_gaussian(const Gaussian& g, const std::string& parameter, double value,
                                 const std::string& what, const std::string& hint);

class GaussianInterpolation {
 public:
  // Throws InputError if the two are of different dimensions or not symmetric positive definite.
  GaussianInterpolation(const Gaussian& g0, const Gaussian& g1, GaussianMethod method);

  // N_x; throws InputError naming x if it is no Gaussian (check_interpolated_gaussian), as an
  // extrapolation (x outside [0, 1]) can give, or far beyond [0, 1] an overflow.
  Gaussian at(double x) const;
  // The drawable principal frame of at(x). For kPaper and kPaperMatched this is the path's own
  // frame, E_x of eq. 18 with axis lengths |(1−x)√λ₀ᵢ + x√λ₁π(i)| in matched order, so that the
  // axes move continuously; for the other methods it is principal_frame(at(x)).
  GaussianFrame frame_at(double x) const;

  GaussianMethod method() const { return method_; }
  int dim() const { return static_cast<int>(g0_.mean.size()); }
  // The axis pairing of kPaper / kPaperMatched; empty for the other methods.
  const EigenMatching& matching() const { return matching_; }

 private:
  Eigen::MatrixXd covariance_at(double x) const;

  GaussianMethod method_;
  Gaussian g0_, g1_;  // symmetrized copies of the inputs
  // kPaper, kPaperMatched: the matched frames and R₀→₁ = E₁PS E₀ᵀ decomposed once (eq. 18).
  EigenMatching matching_;
  std::optional<RotationPower> rotation_;
  // kLogEuclidean: log Σ₀, log Σ₁.
  Eigen::MatrixXd log0_, log1_;
  // kAffineInvariant: Σ₀^½ and the eigen-decomposition of M = Σ₀^-½ Σ₁ Σ₀^-½.
  Eigen::MatrixXd sqrt0_, m_vectors_;
  Eigen::VectorXd m_values_;
  // kBuresWasserstein: the transport map T.
  Eigen::MatrixXd transport_;
};

// The principal frame of one Gaussian (eigen-decomposition, descending, det E = +1); declared in
// math/gaussian.h:
//   GaussianFrame principal_frame(const Gaussian& g);
// Bhattacharyya distance (method.md §5); declared in math/bhattacharyya.h:
//   double bhattacharyya_distance(const Gaussian& g0, const Gaussian& g1);

}  // namespace ndr
