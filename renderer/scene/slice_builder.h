#pragma once
// SliceBuilder: an object's "slice" (scenes/README.md, Slices) → ObjectSlice (scene.h): the
// hyperplane's keys as a HyperplanePath (math/hyperplane_path.h), and what the cut of the object's
// kind needs: a polytope's faces and cells (built here, counted by the face limits like drawn
// faces), a mesh's or OFF file's faces, a Gaussian's (n−1)-D template.
//
// A slice key's missing "normal" or "offset" is the key before's; the first key's, the slice's
// own "normal" (default: the last axis, e_{n−1}) and "offset" (default 0). Normals are
// normalised: the hyperplane is {x : n̂·x = d}, d the signed distance from the origin.

#include <ndrender/scene/build_state.h>
#include <ndrender/scene/scene.h>

#include <optional>

namespace ndr {

// nullopt when the object has no "slice". Call after the object's faces and cells are built.
std::optional<ObjectSlice> object_slice(BuildState& state, const ObjectDescription& od,
                                        SceneObject& o);

}  // namespace ndr
