// GuidedSearch: tourr's search_geodesic (guided_search.h).
#include <ndrender/math/guided_search.h>
#include <ndrender/math/plane_geodesic.h>

#include <cmath>
#include <optional>

namespace ndr {
namespace {

// The frame `angle` radians of arc along the plane geodesic from `from` towards `to` (negative:
// backwards); `from` itself when the planes coincide.
Eigen::MatrixXd step_angle(const PlaneGeodesic& g, const Eigen::MatrixXd& from, double angle) {
  const double length = g.length();
  return length > 0 ? g.frame(angle / length) : from;
}

struct Peak {
  Eigen::MatrixXd frame;
  double index;
};

// Golden-section search for the largest index along the geodesic, over [−max_step, max_step].
Peak path_peak(const ProjectionPursuit& index, const Eigen::MatrixXd& from, const PlaneGeodesic& g,
               const GuidedSearchSettings& s) {
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  double lo = -s.max_step, hi = s.max_step;
  double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
  double fa = index(step_angle(g, from, a)), fb = index(step_angle(g, from, b));
  while (hi - lo > s.tolerance) {
    if (fa >= fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - ratio * (hi - lo);
      fa = index(step_angle(g, from, a));
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + ratio * (hi - lo);
      fb = index(step_angle(g, from, b));
    }
  }
  const double best = fa >= fb ? a : b;
  return {step_angle(g, from, best), std::max(fa, fb)};
}

}  // namespace

Eigen::MatrixXd random_frame(int n, int d, PortableRandom& random) {
  Eigen::MatrixXd g(n, d);
  for (int j = 0; j < d; ++j)
    for (int i = 0; i < n; ++i) g(i, j) = random.normal();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, d);
  // Signs as the positive-diagonal QR, so the frame depends on the normals only.
  for (int j = 0; j < d; ++j)
    if (qr.matrixQR()(j, j) < 0) q.col(j) = -q.col(j);
  return q;
}

std::vector<GuidedTarget> guided_targets(const ProjectionPursuit& index,
                                         const Eigen::MatrixXd& start, int max_targets,
                                         PortableRandom& random, const GuidedSearchSettings& s) {
  const int n = static_cast<int>(start.rows()), d = static_cast<int>(start.cols());
  std::vector<GuidedTarget> targets{{start, index(start)}};
  while (static_cast<int>(targets.size()) < max_targets) {
    const GuidedTarget& current = targets.back();
    bool accepted = false;
    for (int attempt = 0; attempt < s.max_tries && !accepted; ++attempt) {
      // find_best_dir
      std::optional<PlaneGeodesic> best;
      double best_score = -HUGE_VAL;
      for (int k = 0; k < s.directions; ++k) {
        PlaneGeodesic g(current.frame, random_frame(n, d, random));
        const double score = std::max(index(step_angle(g, current.frame, s.probe)),
                                      index(step_angle(g, current.frame, -s.probe)));
        if (score > best_score || !best) {
          best_score = score;
          best.emplace(std::move(g));
        }
      }
      Peak peak = path_peak(index, current.frame, *best, s);
      if (peak.index - current.index > s.min_gain * std::abs(current.index) &&
          peak.index > current.index) {
        targets.push_back({std::move(peak.frame), peak.index});
        accepted = true;
      }
    }
    if (!accepted) break;  // a local maximum
  }
  return targets;
}

}  // namespace ndr
