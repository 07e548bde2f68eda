#pragma once
// SceneSettingsBuilder: the scene's "camera", "animation" and "image" → Camera, AnimationSettings
// and ImageSettings (scene.h), every value checked against its key (scene_key_table.h). The
// camera's keys move it like an object's (pose_path_builder.h); without "frames", the animation
// runs to the last key of any object or the camera (BuildState::last_key_frame), so the camera
// is built after the objects and the animation after the camera.

#include <ndrender/scene/build_state.h>
#include <ndrender/scene/scene.h>

namespace ndr {

Camera camera(BuildState& state, const CameraDescription& cd);
AnimationSettings animation(const BuildState& state);
ImageSettings image(const BuildState& state);

}  // namespace ndr
