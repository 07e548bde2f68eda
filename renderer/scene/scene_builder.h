#pragma once
// SceneBuilder: SceneDescription → Scene. It applies the defaults (scenes/README.md), checks every
// value's range and every dimension against n, checks that key matrices are rotations (eq. 1),
// that key frames increase, that the scene fits the size limits (scene_limits.h), reads the
// referenced OFF and point files, generates the shapes (renderer/geometry/) and turns the keys
// into PosePath (eq. 13) and GaussianPath (eqs. 16-19) objects.
//
// Every error is an InputError at the location of the offending value: "file:line:col: /pointer:
// what is wrong; expected what".
//
// The parts, in the order they are built: the sizes the description predicts
// (scene_size_check.h); each object's mesh (shape_builder.h), Gaussian (gaussian_builder.h),
// style and trails (style_builder.h), faces or cells (faces_and_cells.h), colours per element
// and motion (pose_path_builder.h); the camera, animation and image (scene_settings_builder.h);
// the overlay (overlay_builder.h); and the spins. Ranges and defaults are the keys' of
// scene_key_table.h.

#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_description.h>

namespace ndr {

// `threads`: for generating the big shapes (a hypercube of 2^14 vertices and more); ≤ 0: every
// core. The scene is the same for any count.
Scene build_scene(const SceneDescription& description, int threads = 0);

}  // namespace ndr
