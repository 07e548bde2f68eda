#pragma once
// CoverageProfile: how much of a pixel a stroke covers, as a function of the distance d from the
// pixel centre to the stroke's centre line (a segment; a dot is a segment of length zero).
//
// A stroke of half-width h is the band |s| ≤ h across the line. Filtered by a 1-D pixel filter k
// across it, the coverage is  c(d) = ∫_{d−h}^{d+h} k(s) ds  (exact for long straight strokes; at
// round caps and dots it is the usual approximation). The quality level picks k:
//   0  none:  c = 1 if d ≤ max(h, ½), else 0 (aliased; never thinner than one pixel)
//   1  box,  radius ½:  the unit pixel's overlap with the band
//   2  tent, radius 1:  k(s) = 1 − |s|                       (default: smooth, still crisp)
//   3  Gaussian, σ = ½ px, cut at 3σ                       (smoothest)
// Every k integrates to 1 and its integer translates sum to 1 (box, tent) or nearly (Gaussian:
// within ±1.5 %), so
// the coverage summed over a column across a long line is its width: strokes keep their weight at
// any position and slope.
//
// c is tabulated against d: kTableSize entries over [0, R), R the reach h + filter radius, each
// holding c at the middle of its interval (so within ½·R/kTableSize px of the exact d; the
// filters' slopes are at most 1). Indexing by d² instead would save the square root but not the
// accuracy: the box filter at h = ½ has a kink at d = 0, where d² resolves d poorly.

#include <cmath>
#include <vector>

namespace ndr {

class CoverageProfile {
 public:
  static constexpr int kTableSize = 1024;

  CoverageProfile() : CoverageProfile(0.5f, 2) {}
  CoverageProfile(float half_width, int quality);

  float half_width() const { return half_width_; }
  int quality() const { return quality_; }
  float reach() const { return reach_; }  // coverage is 0 at distances ≥ reach
  float reach_squared() const { return reach_squared_; }

  // The exact filtered coverage at distance d (what the table samples).
  float exact(float d) const;
  // The tabulated coverage at squared distance d2 (0 beyond the reach).
  float at_squared(float d2) const {
    const int i = static_cast<int>(std::sqrt(d2) * index_scale_);
    return i < kTableSize ? table_[i] : 0.0f;
  }

 private:
  float half_width_;
  int quality_;
  float reach_;
  float reach_squared_;
  float index_scale_;
  std::vector<float> table_;
};

}  // namespace ndr
