#pragma once
// GaussianPath: a Gaussian as a function of time through any number of keys. Every time is
// evaluated in closed form from the keys, never accumulated. Holds before the first key and after
// the last.
//
// Geodesic (default): each segment is interpolated by GaussianInterpolation (the paper's method by
// default): between keys a and b, N(t) = N_{a→b}(x) with x = (t − t_a)/(t_b − t_a).
//
// Catmull-Rom and B-spline: the paper's decomposition Σ = E Λ Eᵀ (eq. 19) carried through
// all the keys at once. The keys' principal frames are matched in a chain, each against the one
// before it as already matched (match_frames: the order or the assignment of the method, then the
// sign rule of method.md §4), giving frames A_0 … A_{K−1} in SO(n) whose columns correspond. The
// frames follow the rotation spline of math/rotation_spline.h, and the mean and the axis lengths
// √λ follow its Euclidean weights, as the translation of a pose does; Σ(t) = A(t) Λ(t) A(t)ᵀ.
// With two keys this is exactly the paper's eqs. 16-19. A spline of lengths can overshoot below
// zero between keys far apart in size; the axis length is then its magnitude (as for
// extrapolation in GaussianInterpolation::frame_at). Only the methods for which follows_axes()
// holds have axes to follow, so the other methods accept only kGeodesic.
//
// Easing (GaussianKey::ease, easing.h): the segment parameter is remapped, x' = ease(x), before
// eqs. 16-19 (or, for a spline, t' = t_a + x'·(t_b − t_a)); the path is the same, only its timing
// changes.

#include <ndrender/math/easing.h>
#include <ndrender/math/gaussian_interpolation.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/math/rotation_spline.h>

#include <optional>
#include <vector>

namespace ndr {

struct GaussianKey {
  double time = 0;
  Gaussian gaussian;
  Easing ease{};  // the timing of the segment that ends at this key (easing.h)
};

class GaussianPath {
 public:
  GaussianPath() = default;  // empty: at() and frame_at() return an empty (0-D) Gaussian
  // Keys: at least one, finite strictly increasing times, one dimension, each a valid Gaussian
  // (check_gaussian); throws InputError naming the key ("key 2: ...") if not, or if a spline
  // interpolation is asked of a method other than kPaper / kPaperMatched.
  explicit GaussianPath(std::vector<GaussianKey> keys,
                        GaussianMethod method = GaussianMethod::kPaper,
                        RotationInterpolation interpolation = RotationInterpolation::kGeodesic);

  // Throws InputError naming t where the result is no Gaussian (check_interpolated_gaussian);
  // frame_at() instead draws a zero-length axis.
  Gaussian at(double t) const;
  GaussianFrame frame_at(double t) const;
  const std::vector<GaussianKey>& keys() const;
  GaussianMethod method() const { return method_; }

 private:
  // The segment holding t and its local parameter x ∈ [0, 1]; −1 before the first key or after
  // the last (or with a single key), where the path holds the nearest key.
  struct Place {
    int segment = -1;
    int key = 0;  // the key held when segment < 0
    double x = 0;
  };
  Place locate(double t) const;
  GaussianFrame spline_frame_at(double t) const;
  // A spline is evaluated at t_a + ease(x)·(t_b − t_a) of the key segment holding t.
  double eased_time(double t) const;

  std::vector<GaussianKey> keys_;
  GaussianMethod method_ = GaussianMethod::kPaper;
  std::vector<GaussianInterpolation>
      segments_;  // kGeodesic: segments_[i] from keys_[i] to keys_[i+1]
  // Splines (empty for kGeodesic): rotation = the matched frame A(t), translation = (μ(t), √λ(t))
  // stacked (2n entries).
  std::optional<RotationSpline> spline_;
};

}  // namespace ndr
