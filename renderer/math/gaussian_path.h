#pragma once
// GaussianPath: a Gaussian as a function of time through any number of keys, each segment
// interpolated by GaussianInterpolation (the paper's method by default): between keys a and b,
// N(t) = N_{a→b}(x) with x = (t − t_a)/(t_b − t_a). Every time is evaluated in closed form from
// its segment, never accumulated. Holds before the first key and after the last.
//
// IMPLEMENTATION OWNER: Gaussian work.

#include <vector>

#include "math/gaussian_interpolation.h"

namespace ndr {

struct GaussianKey {
  double time = 0;
  Gaussian gaussian;
};

class GaussianPath {
 public:
  GaussianPath() = default;  // empty: at() and frame_at() return an empty (0-D) Gaussian
  // Keys: at least one, finite strictly increasing times, one dimension, each a valid Gaussian
  // (check_gaussian); throws InputError naming the key ("key 2: ...") if not.
  explicit GaussianPath(std::vector<GaussianKey> keys, GaussianMethod method = GaussianMethod::kPaper);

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

  std::vector<GaussianKey> keys_;
  GaussianMethod method_ = GaussianMethod::kPaper;
  std::vector<GaussianInterpolation> segments_;  // segments_[i] runs from keys_[i] to keys_[i+1]
};

}  // namespace ndr
