#pragma once
// dict_scene: a Scene.from_dict dict as the scene parser's input — the dict's JSON text
// (json.dumps: numpy numbers and arrays become numbers and lists) and, apart from that text, the
// numpy arrays of its point sets and meshes, which go to the builder as they are:
//   {"type": "points", "points": X, "data": {"name": column, …}}: X an (N, n) array of numbers,
//     each column N numbers or N strings (geometry/point_table.h);
//   {"type": "mesh", "vertices": V, "edges": E, "faces": F}: V an (N, n) array of numbers, E an
//     (M, 2) and F a (K, k) array of indices (geometry/mesh_arrays.h); a list given instead of E
//     or F (faces of mixed sizes) stays in the text.
// The text ends with a comment holding the arrays' SHA-256, so the render manifest, which hashes
// the text (output/render_manifest.h), tells two scenes with other arrays apart. Errors name the
// dict's key path: "<dict>: /objects/0/shape/edges/12/1: …" (SceneError), or a TypeError naming
// the key. Call with the GIL held.

#include <ndrender/geometry/mesh_arrays.h>
#include <ndrender/geometry/point_table.h>
#include <ndrender/scene/scene_description.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

namespace ndr::python {

struct DictScene {
  std::string text;
  struct Points {
    std::size_t object = 0;
    std::shared_ptr<PointTable> table;
  };
  struct Mesh {
    std::size_t object = 0;
    std::shared_ptr<MeshArrays> arrays;
  };
  std::vector<Points> points;
  std::vector<Mesh> meshes;

  // The arrays into the parsed description's shapes (the builder takes them once).
  void attach_arrays(SceneDescription& description) const;
};

DictScene dict_scene(const pybind11::dict& d);

}  // namespace ndr::python
