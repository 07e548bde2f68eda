#pragma once
// TourFramesBuilder: the target frames of the tours that choose planes rather than poses
// (scene/tour.h joins them by the plane geodesic):
//  - guided: from the first Haar target's plane (seed), the peaks of a projection pursuit index
//    over the object's points, found by tourr's search_geodesic (math/guided_search.h), at most
//    `targets` of them; the index is taken on the points standardised (every variable centred and
//    scaled to unit variance), the picture shows them as given. lda and pda read the class of each
//    point from the point file's column `class`.
//  - little: every axis d-plane in order, (e0, e1), (e0, e2), …, (e_{n−2}, e_{n−1}) for d = 2
//    (tourr's little_tour), from the identity.
//  - local: from the first Haar target's plane P, `targets` frames that alternate between P and a
//    random plane `angle` degrees of arc away from it (tourr's local_tour).

#include <ndrender/scene/build_state.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ndr {

struct TourFrames {
  Eigen::MatrixXd start;                // the first pose (n × n)
  std::vector<Eigen::MatrixXd> frames;  // n × d each; frames[0] is the start's plane
  std::vector<double> index;            // guided: the index at each frame
  std::string index_name;               // guided: "holes", …
};

// For t.type "guided", "little" or "local"; `points` are the object's vertices (n × N). Throws
// InputError at the offending key.
TourFrames tour_frames(const BuildState& state, const TourDescription& t,
                       const ObjectDescription& od, const Eigen::MatrixXd& points, int d);

}  // namespace ndr
