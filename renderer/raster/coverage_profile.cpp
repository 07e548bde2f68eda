#include <ndrender/raster/coverage_profile.h>

#include <algorithm>
#include <cmath>

namespace ndr {

namespace {
constexpr float kGaussianSigma = 0.5f;
constexpr float kGaussianCut = 3.0f * kGaussianSigma;  // beyond it the filter is ~1 % of its peak

// ∫_{−∞}^{s} k(u) du for each filter.
double box_cdf(double s) { return std::clamp(s + 0.5, 0.0, 1.0); }
double tent_cdf(double s) {
  if (s <= -1) return 0;
  if (s <= 0) return 0.5 * (s + 1) * (s + 1);
  if (s <= 1) return 1 - 0.5 * (1 - s) * (1 - s);
  return 1;
}
double gaussian_cdf(double s) { return 0.5 * std::erfc(-s / (kGaussianSigma * std::sqrt(2.0))); }

float filter_radius(int quality) {
  switch (quality) {
    case 0:
      return 0.0f;
    case 1:
      return 0.5f;
    case 2:
      return 1.0f;
    default:
      return kGaussianCut;
  }
}
}  // namespace

CoverageProfile::CoverageProfile(float half_width, int quality, const StrokeTone& tone)
    : half_width_(std::max(half_width, 0.0f)), quality_(std::clamp(quality, 0, 3)), tone_(tone) {
  // Aliased strokes are drawn at least one pixel wide so thin lines stay connected.
  const float solid = quality_ == 0 ? std::max(half_width_, 0.5f) : half_width_;
  // The aliased reach is nudged out by a hair so that d == h exactly (a pixel centre on the
  // boundary) falls inside the table, as the rule "d ≤ h" says.
  reach_ = quality_ == 0 ? solid * 1.0001f + 1e-4f : half_width_ + filter_radius(quality_);
  reach_squared_ = reach_ * reach_;
  index_scale_ = kTableSize / reach_;
  table_.assign(kTableSize + kSlack, 0.0f);  // the entries past kTableSize: beyond the reach
  for (int i = 0; i < kTableSize; ++i) {
    if (quality_ == 0) {
      // Aliased: an entry is covered when its interval starts inside the stroke (d ≤ h).
      table_[i] = i / index_scale_ <= solid ? 1.0f : 0.0f;
    } else {
      table_[i] = tone_.apply(exact((i + 0.5f) / index_scale_));
    }
  }
}

float CoverageProfile::exact(float d) const {
  const double h = half_width_;
  switch (quality_) {
    case 0:
      return d <= std::max(h, 0.5) ? 1.0f : 0.0f;
    case 1:
      return static_cast<float>(box_cdf(d + h) - box_cdf(d - h));
    case 2:
      return static_cast<float>(tent_cdf(d + h) - tent_cdf(d - h));
    default:
      if (d >= h + kGaussianCut) return 0.0f;
      return static_cast<float>(gaussian_cdf(d + h) - gaussian_cdf(d - h));
  }
}

}  // namespace ndr
