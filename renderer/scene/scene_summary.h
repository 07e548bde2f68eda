#pragma once
// SceneSummary: one paragraph describing a built scene — n, frames and image, each object with its
// vertex and edge counts, and the estimated cost (scene_limits.h: edges, trail dots and memory,
// one frame at a time and for each further frame in flight) — for `ndrender check` and for logs.

#include <ndrender/scene/scene.h>

#include <string>

namespace ndr {

std::string summarize_scene(const Scene& scene);

}  // namespace ndr
