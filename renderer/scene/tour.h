#pragma once
// Tour: a path through target views for exploring high-dimensional data, in the manner of R's
// tourr (Wickham, Cook, Hofmann and Buja 2011): the grand tour visits random targets, the planned
// tour the user's list. Target m is a key; the keys are timed either every F = frames_per_target
// frames, or at a constant angular speed ω (radians per frame), key m + 1 coming ℓ_m/ω frames
// after key m for a step of length ℓ_m. With "loop", the tour returns to its first target, so it
// repeats seamlessly; at a constant speed the loop's length is rounded to whole frames (every
// step's time scaled alike).
//
// Two paths join the targets (maths notes §11):
//  - rotations: the targets are poses, joined by the object's interpolation (the paper's geodesic
//    by default, eq. 13, or a spline); a step's length is ‖θ‖ = √Σθⱼ² of R_{m→m+1}.
//  - planes: only the projection frame F (the first d rows of the pose, transposed) matters; the
//    frame moves along the Grassmann geodesic to the next target's plane without spinning within
//    the plane (math/plane_geodesic.h), length ‖τ‖ of the principal angles. The pose carries the
//    rest along: R(x) = R_m·Q(x)ᵀ, Q turning only the principal planes, written as a relative key
//    exp(x·L)·R_m with L = −R_m·L_Q·R_mᵀ. With "loop" the closing step to the first target is the
//    rotation geodesic, so that frame N is frame 0 exactly.
//
// The grand tour's targets are Haar-random rotations (math/haar_rotation.h) drawn in order from one
// PortableRandom seeded with `seed`: the same seed gives the same targets on every machine. A plane
// tour's target m is the plane of the first d rows of rotation m.

#include <ndrender/math/pose_path.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace ndr {

// `count` Haar-random rotations of SO(n) from `seed`.
std::vector<Eigen::MatrixXd> grand_tour_targets(int n, int count, std::uint64_t seed);

// How a tour's keys are timed: exactly one of the two.
struct TourTiming {
  std::optional<double> frames_per_target;
  std::optional<double> radians_per_frame;
};

// The keys of a rotation tour through `targets` (rotations; translation zero) from frame 0, each
// segment with `ease`, and with `loop` a last key back at the first target.
std::vector<PoseKey> tour_keys(const std::vector<Eigen::MatrixXd>& targets,
                               const TourTiming& timing, bool loop, const Easing& ease);
// The same with a fixed number of frames per target.
std::vector<PoseKey> tour_keys(const std::vector<Eigen::MatrixXd>& targets, int frames_per_target,
                               bool loop, const Easing& ease);

// The keys of a plane tour: key 0 the first target's pose, then one relative key per step that
// moves the first d rows' plane to the next target's (and with `loop` an absolute key back at the
// first pose). Throws InputError when a constant speed meets a step of length 0.
std::vector<PoseKey> plane_tour_keys(const std::vector<Eigen::MatrixXd>& targets, int d,
                                     const TourTiming& timing, bool loop, const Easing& ease);

// The same from a start pose through frames (n × d each; frames[0] is the start's plane).
std::vector<PoseKey> plane_tour_keys(const Eigen::MatrixXd& start,
                                     const std::vector<Eigen::MatrixXd>& frames,
                                     const TourTiming& timing, bool loop, const Easing& ease);

// The frame F = Rᵀ's first d columns: the plane the first d rows of a pose project onto.
Eigen::MatrixXd projection_frame(const Eigen::MatrixXd& rotation, int d);

}  // namespace ndr
