#pragma once
// GuidedSearch: the targets of a guided tour, by R's tourr's search_geodesic (Cook, Buja, Cabrera
// and Hurley 1995; Wickham, Cook, Hofmann and Buja 2011; maths notes §12). From the current
// frame F:
//  1. find_best_dir: draw `directions` random frames (orthonormalised normal n × d matrices from
//     the seeded PortableRandom) and keep the one whose plane geodesic from F scores best a small
//     step `probe` (radians of arc) forwards or backwards;
//  2. find_path_peak: along that geodesic, the step α ∈ [−max_step, max_step] that maximises the
//     index (golden-section search to `tolerance` radians; tourr uses R's optimize);
//  3. accept the peak as the next target if it improves the index by more than `min_gain`
//     relative to the current value; otherwise try again, up to `max_tries` times. When no try
//     succeeds the current frame is a local maximum and the search stops.
// So the index never decreases from one target to the next, and the same seed gives the same
// targets.

#include <ndrender/math/haar_rotation.h>
#include <ndrender/math/projection_pursuit.h>

#include <Eigen/Dense>
#include <numbers>
#include <vector>

namespace ndr {

struct GuidedSearchSettings {
  int max_tries = 25;  // tourr's guided_tour max.tries
  int directions = 5;  // tourr's search_geodesic n
  double probe = 0.01;
  double max_step = std::numbers::pi / 4;
  double tolerance = 0.01;
  double min_gain = 0.001;
};

struct GuidedTarget {
  Eigen::MatrixXd frame;  // n × d
  double index = 0;
};

// A random n × d frame (orthonormal columns) from `random`.
Eigen::MatrixXd random_frame(int n, int d, PortableRandom& random);

// `start` (its index included) and the accepted peaks after it, at most `max_targets` in all.
std::vector<GuidedTarget> guided_targets(const ProjectionPursuit& index,
                                         const Eigen::MatrixXd& start, int max_targets,
                                         PortableRandom& random,
                                         const GuidedSearchSettings& settings = {});

}  // namespace ndr
