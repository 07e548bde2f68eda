#include <ndrender/scene/scene_key_table.h>
#include <ndrender/scene/scene_keys.h>
#include <ndrender/scene/scene_parser.h>

#include <iterator>

namespace ndr {

std::map<std::string, std::vector<std::string>> scene_keys() {
  // One of each section and each shape type; the values only need the right JSON types.
  static const char* const kEverySection = R"({
    "name": "every_section", "dim": 4, "animation": {}, "image": {},
    "camera": {"keys": [{"frame": 0}], "schlegel": {"facet": 0}},
    "overlay": {"title": {"text": ""}, "counter": {}, "axes": {}, "legend": {}, "color_bar": {}},
    "objects": [
      {"shape": {"type": "hypercube"}, "style": {}, "trails": [{"vertices": [0]}],
       "keys": [{"frame": 0}],
       "tour": {"type": "planned", "targets": [{}], "slice": {"half_width": 1}},
       "labels": [{"vertex": 0, "text": ""}], "arrows": [{}],
       "slice": {"keys": [{"frame": 0}]}},
      {"shape": {"type": "simplex"}}, {"shape": {"type": "cross-polytope"}},
      {"shape": {"type": "24-cell"}}, {"shape": {"type": "120-cell"}},
      {"shape": {"type": "600-cell"}}, {"shape": {"type": "off"}}, {"shape": {"type": "mesh"}},
      {"shape": {"type": "points"}},
      {"shape": {"type": "gaussian", "keys": [{"frame": 0, "mean": [0], "cov": [1]}]}}
    ]
  })";
  return scene_keys_read(kEverySection);
}

const std::vector<std::string>& interpolation_names() {
  static const std::vector<std::string> names(std::begin(scene_key::kInterpolationNames),
                                              std::end(scene_key::kInterpolationNames));
  return names;
}

}  // namespace ndr
