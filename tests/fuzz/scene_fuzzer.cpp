// libFuzzer: the scene loader's two stages (scene/scene_parser.h, scene/scene_builder.h) on any
// bytes: parse the text as a scene file in scenes/ (so that its data/… files resolve), then
// build the scene (defaults, ranges, rotations, shapes, OFF and point files, limits).
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string scenes = std::string(NDRENDER_SOURCE_DIR) + "/scenes";
  ndr::fuzz::accept_input_errors([&] {
    const ndr::SceneDescription description = ndr::parse_scene(
        std::string(ndr::fuzz::bytes_of(data, size)), scenes + "/fuzz.json", scenes);
    const ndr::Scene scene = ndr::build_scene(description);
    ndr::fuzz::require(scene.dim >= 2);
  });
  return 0;
}
