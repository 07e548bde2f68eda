#pragma once
// SceneKeys: every key a scene file may contain, section by section. The parser accepts exactly
// these (anything else is an "unknown key" error with a suggestion); tests check that
// scenes/scene.schema.json and scenes/README.md list the same keys.

#include <map>
#include <string>
#include <vector>

namespace ndr {

// Sections: "scene", "animation", "image", "camera", "object", "style", "trail", "key",
// "gaussian key", and "shape <type>" for each shape type.
const std::map<std::string, std::vector<std::string>>& scene_keys();
// The shape types, in the order scenes/README.md lists them.
const std::vector<std::string>& shape_types();
// "geodesic", "catmull-rom", "bspline".
const std::vector<std::string>& interpolation_names();

}  // namespace ndr
