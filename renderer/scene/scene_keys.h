#pragma once
// SceneKeys: the keys and names of the scene format as the parser reads them, for the tests that
// check that scenes/scene.schema.json and scenes/README.md describe the same format. The keys are
// not a second list: they are what the parser asks for (scene_keys_read) when it reads a scene
// that holds every section.

#include <map>
#include <string>
#include <vector>

namespace ndr {

// Sections: "scene", "animation", "image", "camera", "object", "style", "trail", "key",
// "gaussian key", "tour", "tour target", "label", "overlay", "overlay title", "overlay counter",
// "overlay axes", "overlay legend", "overlay color bar", "slice", "slice key", "schlegel", and
// "shape <type>" for each shape type.
std::map<std::string, std::vector<std::string>> scene_keys();
// "geodesic", "catmull-rom", "bspline".
const std::vector<std::string>& interpolation_names();

}  // namespace ndr
