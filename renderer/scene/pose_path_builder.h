#pragma once
// PosePathBuilder: the motion of an object or the camera → a PosePath (math/pose_path.h): its
// keys (absolute poses as "rotations" or a rotation "matrix", relative "turn"s, translations and
// easing; motion_builder.h), or the keys a "tour" makes (scene/tour.h), and the constant "spin"
// on top once the animation's length is known. Matrices are snapped to the nearest rotation
// within kSceneRotationTolerance.

#include <ndrender/math/pose_path.h>
#include <ndrender/scene/build_state.h>
#include <ndrender/scene/scene.h>

#include <optional>

namespace ndr {

// InputError unless `frame` comes strictly after `previous`, by at least keys_far_enough_apart.
void check_increasing(const Located<double>& frame, const Located<double>& previous);

// The keys (none: one identity key), joined by `interpolation` and timed by `ease`. Warns, in
// state.warnings, about "rotations" keys the geodesic cannot follow.
PosePath pose_path(BuildState& state, const std::optional<KeyListDescription>& keys,
                   const Field<std::string>& interpolation, const SceneKey& interpolation_key,
                   const std::optional<EaseDescription>& ease);
// An object's "tour": keys through its targets (scene/tour.h), timed by frames_per_target or
// angular_speed; `points` are the object's vertices, which a guided tour scores. A guided tour
// writes the index at each target into `record`.
PosePath tour_path(BuildState& state, const TourDescription& tour, const ObjectDescription& od,
                   const Eigen::MatrixXd& points, TourRecord* record);
// The objects' and the camera's "spin", once the animation's length is known: the period is the
// frame count with "loop", else the span from the first frame to the last.
void apply_spins(const BuildState& state, Scene& scene);

}  // namespace ndr
