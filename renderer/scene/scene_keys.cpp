#include "scene/scene_keys.h"

namespace ndr {

const std::map<std::string, std::vector<std::string>>& scene_keys() {
  static const std::map<std::string, std::vector<std::string>> keys = {
      {"scene", {"$schema", "name", "dim", "animation", "image", "camera", "objects"}},
      {"animation", {"frames", "fps"}},
      {"image", {"width", "height", "background", "background_alpha", "antialias"}},
      {"camera",
       {"projection", "focal_length", "eye_distance", "scale", "margin", "keys", "interpolation"}},
      {"object", {"name", "shape", "style", "trails", "keys", "interpolation"}},
      {"style",
       {"edge_color", "vertex_color", "opacity", "edge_width", "vertex_radius", "depth_cue",
        "depth_cue_strength", "depth_color"}},
      {"trail", {"vertices", "color", "dot_radius", "every", "length"}},
      {"key", {"frame", "matrix", "rotations", "translation"}},
      {"gaussian key", {"frame", "mean", "cov"}},
      {"shape hypercube", {"type", "scale"}},
      {"shape simplex", {"type", "scale"}},
      {"shape cross-polytope", {"type", "scale"}},
      {"shape 24-cell", {"type", "scale"}},
      {"shape 120-cell", {"type", "scale"}},
      {"shape 600-cell", {"type", "scale"}},
      {"shape off", {"type", "file", "scale"}},
      {"shape mesh", {"type", "vertices", "edges", "scale"}},
      {"shape points", {"type", "file", "scale"}},
      {"shape gaussian", {"type", "keys", "mean", "cov", "method", "sigma", "segments"}},
  };
  return keys;
}

const std::vector<std::string>& shape_types() {
  static const std::vector<std::string> types = {
      "hypercube", "simplex", "cross-polytope", "24-cell", "120-cell",
      "600-cell",  "off",     "mesh",           "points",  "gaussian"};
  return types;
}

const std::vector<std::string>& interpolation_names() {
  static const std::vector<std::string> names = {"geodesic", "catmull-rom", "bspline"};
  return names;
}

}  // namespace ndr
