#include <ndrender/scene/scene_files.h>

namespace ndr {

std::vector<std::filesystem::path> scene_data_files(const SceneDescription& description) {
  std::vector<std::filesystem::path> files;
  for (const ObjectDescription& object : description.objects) {
    if (!object.shape.file) continue;
    const std::filesystem::path p = object.shape.file->value;
    files.push_back(p.is_absolute() ? p : std::filesystem::path(description.directory) / p);
  }
  return files;
}

}  // namespace ndr
