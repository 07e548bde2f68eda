#pragma once
// Tour: a path through target poses for exploring high-dimensional data, in the manner of R's
// tourr (Wickham, Cook, Hofmann and Buja 2011): the grand tour visits random targets, the planned
// tour the user's list. Target m is a key at frame m·F (F = frames_per_target); the keys are joined
// by the object's interpolation (the paper's geodesic by default, eq. 13, or a spline) and its
// easing. With "loop", the tour returns to its first target at frame K·F, so it repeats seamlessly.
//
// The grand tour's targets are Haar-random rotations (math/haar_rotation.h) drawn in order from one
// PortableRandom seeded with `seed`: the same seed gives the same targets on every machine.

#include <ndrender/math/pose_path.h>

#include <cstdint>
#include <vector>

namespace ndr {

// `count` Haar-random rotations of SO(n) from `seed`.
std::vector<Eigen::MatrixXd> grand_tour_targets(int n, int count, std::uint64_t seed);

// The keys of a tour through `targets` (rotations; translation zero), one every
// `frames_per_target` frames from frame 0, each segment with `ease`, and with `loop` a last key
// back at the first target.
std::vector<PoseKey> tour_keys(const std::vector<Eigen::MatrixXd>& targets, int frames_per_target,
                               bool loop, const Easing& ease);

}  // namespace ndr
