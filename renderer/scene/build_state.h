#pragma once
// BuildState: what build_scene() (scene_builder.h) carries from one part of a scene to the next
// while it builds it: the description and its dimension, the running totals that the size limits
// are checked against (scene_size_check.h), the last key frame (the animation's length when it
// has no "frames"), and the warnings for Scene::warnings.

#include <ndrender/geometry/wire_mesh.h>
#include <ndrender/scene/scene_description.h>

#include <string>
#include <vector>

namespace ndr {

struct BuildState {
  BuildState(const SceneDescription& d, int thread_count) : description(d), threads(thread_count) {}

  const SceneDescription& description;
  int threads = 0;  // for make_hypercube
  int dim = 4;
  MeshSize total;          // the objects built so far
  double total_faces = 0;  // the polygons they draw
  double last_key_frame = 0;
  SourceLocation last_key_where;
  std::vector<std::string> warnings;

  // "animation": {"loop": true}.
  bool loops() const {
    return description.animation && description.animation->loop &&
           description.animation->loop->value;
  }
  // The last key of any object, Gaussian or the camera: without "frames", the animation ends
  // there.
  void note_frame(const Located<double>& frame) {
    if (frame.value > last_key_frame) {
      last_key_frame = frame.value;
      last_key_where = frame.where;
    }
  }
  void note_frames(const std::optional<KeyListDescription>& keys) {
    if (keys)
      for (const auto& k : keys->keys) note_frame(k.frame);
  }
};

}  // namespace ndr
