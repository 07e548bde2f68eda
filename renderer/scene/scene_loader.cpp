#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/scene/scene_parser.h>

namespace ndr {

Scene load_scene(const std::filesystem::path& path, int threads) {
  return build_scene(parse_scene_file(path), threads);
}

}  // namespace ndr
