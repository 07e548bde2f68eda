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
// An object's "tour": keys at frames 0, F, 2F, … through the targets.
PosePath tour_path(BuildState& state, const TourDescription& tour, const ObjectDescription& od);
// The objects' and the camera's "spin", once the animation's length is known: the period is the
// frame count with "loop", else the span from the first frame to the last.
void apply_spins(const BuildState& state, Scene& scene);

}  // namespace ndr
