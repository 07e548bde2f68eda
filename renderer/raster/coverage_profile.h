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
// c is tabulated against d: kTableSize entries over [0, R), R the reach h + filter radius (then
// zeros), each holding c at the middle of its interval (so within ½·R/kTableSize px of the exact d;
// the filters' slopes are at most 1), passed through the stroke's tone curve (stroke_tone.h: the
// identity by default; the exact() values are the filter's alone). Indexing by d² instead would
// save the square root but not the accuracy: the box filter at h = ½ has a kink at d = 0, where d²
// resolves d poorly.

#include <ndrender/raster/stroke_tone.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ndr {

class CoverageProfile {
 public:
  static constexpr int kTableSize = 1024;
  static constexpr int kSlack = 8;  // zero entries past the reach

  CoverageProfile() : CoverageProfile(0.5f, 2) {}
  CoverageProfile(float half_width, int quality, const StrokeTone& tone = {});

  float half_width() const { return half_width_; }
  int quality() const { return quality_; }
  const StrokeTone& tone() const { return tone_; }
  float reach() const { return reach_; }  // coverage is 0 at distances ≥ reach
  float reach_squared() const { return reach_squared_; }

  // The exact filtered coverage at distance d (what the table samples).
  float exact(float d) const;
  // The tabulated coverage at distance 0 ≤ d < 2³¹/kTableSize·R (0 at and beyond the reach),
  // without a branch: the table has one more entry, 0, that every distance beyond the reach
  // maps to (an integer min, which compiles to a conditional move).
  float at_distance(float d) const { return lookup().at_distance(d); }
  // The same at squared distance d2.
  float at_squared(float d2) const { return at_distance(std::sqrt(d2)); }

  // The table as plain values, for inner loops: a local copy that stores to float pixels cannot
  // alias, so the compiler keeps it in registers.
  struct Lookup {
    const float* table;
    float index_scale;
    float at_distance(float d) const { return at_index(d * index_scale); }
    // At a distance already multiplied by index_scale.
    float at_index(float scaled) const {
      const int i = static_cast<int>(scaled);
      return table[i < kTableSize ? i : kTableSize];
    }
    // The same without the bound, for distances known to be within the reach up to rounding
    // (the interior of a stroke's band): the table's kSlack extra zeros absorb the rounding.
    float at_index_within_reach(float scaled) const { return table[static_cast<int>(scaled)]; }
    float at_squared(float d2) const { return at_distance(std::sqrt(d2)); }
  };
  Lookup lookup() const { return {table_.data(), index_scale_}; }

 private:
  float half_width_;
  int quality_;
  StrokeTone tone_;
  float reach_;
  float reach_squared_;
  float index_scale_;
  std::vector<float> table_;
};

}  // namespace ndr
