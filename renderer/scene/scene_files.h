#pragma once
// scene_data_files: the files a scene reads besides itself — every object's OFF or point file, in
// scene order, resolved against the scene's folder. What the render manifest hashes
// (output/render_manifest.h) and what `ndrender preview` watches (preview/scene_watch.h).

#include <ndrender/scene/scene_description.h>

#include <filesystem>
#include <vector>

namespace ndr {

std::vector<std::filesystem::path> scene_data_files(const SceneDescription& description);

}  // namespace ndr
