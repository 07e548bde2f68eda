#pragma once
// MotionBuilder: the motion keys of motion_description.h → the maths types (Easing, RelativeTurn),
// and the warning for absolute keys that the geodesic cannot honour. Errors are InputErrors at
// the offending value, like the rest of build_scene().

#include <ndrender/math/easing.h>
#include <ndrender/math/relative_turn.h>
#include <ndrender/scene/scene_description.h>

#include <optional>
#include <string>
#include <vector>

namespace ndr {

// "ease": a name of Easing::names(), or [x1, y1, x2, y2] with x1, x2 ∈ [0, 1] and finite y's.
Easing build_easing(const EaseDescription& ease);
// The key's own "ease", else the object's or camera's default, else linear.
Easing easing_or(const std::optional<EaseDescription>& own,
                 const std::optional<EaseDescription>& fallback);

// "turn": [[i, j, degrees], …] → L = Σ θ_k L_{i_k j_k} (θ in radians); axes 0 … n−1, i ≠ j.
RelativeTurn build_turn(int n, const PlaneAngleListDescription& turn);
// "spin": [[i, j, turns], …] → the generator S with angles 2π·turns.
RelativeTurn build_spin(int n, const PlaneAngleListDescription& spin);

// The warning for an absolute "rotations" key that the geodesic from the key before cannot
// follow: some plane's angle (summed over the list, [j, i, θ] counted as [i, j, −θ], a plane not
// listed at 0) differs from the previous key's by more than 180°, or both keys give the same pose
// while their angles differ. Exactly 180° is a half-turn the geodesic makes (maths notes §1.1).
// Both keys must be written as "rotations" (or as neither: the identity); nullopt otherwise or
// when the geodesic honours the angles. `poses_equal`: R_b = R_a to rounding. The text is
// "<where>: <what>; <what to write instead>".
std::optional<std::string> unreachable_rotation_warning(const PoseKeyDescription& previous,
                                                        const PoseKeyDescription& key,
                                                        bool poses_equal);

}  // namespace ndr
