#pragma once
// GaussianPath: a Gaussian as a function of time through any number of keys, each segment
// interpolated by GaussianInterpolation (the paper's method by default). Holds before the first
// key and after the last.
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
  GaussianPath() = default;
  // Keys: strictly increasing times, one dimension; throws InputError if not.
  explicit GaussianPath(std::vector<GaussianKey> keys, GaussianMethod method = GaussianMethod::kPaper);

  Gaussian at(double t) const;
  GaussianFrame frame_at(double t) const;
  const std::vector<GaussianKey>& keys() const;
};

}  // namespace ndr
