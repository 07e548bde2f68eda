#pragma once
// MeshArrays: a "mesh" shape given in memory (Python's Scene.from_dict with numpy arrays) instead
// of JSON lists: the vertices as a dim × V matrix, the edges and the faces as flat arrays of
// indices, so that a million vertices reach the builder without a detour through text.
//
// take_mesh_arrays() checks them by the rules of the lists (scene/shape_builder.cpp): dim
// coordinates a vertex, every coordinate finite, each edge two distinct vertices in range
// (explicit_mesh.h), each face at least 3 distinct vertices in range. Each error names the
// element's JSON pointer below its array's key, "<dict>: /objects/0/shape/edges/12/1: …", one line.

#include <ndrender/core/error.h>
#include <ndrender/geometry/wire_mesh.h>

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <vector>

namespace ndr {

struct MeshArrays {
  Eigen::MatrixXd vertices;  // dim × V, one column a vertex
  SourceLocation vertices_where;
  std::optional<std::vector<std::int64_t>> edges;  // 2 indices an edge
  SourceLocation edges_where;
  std::optional<std::vector<std::int64_t>> faces;  // face_size indices a face
  int face_size = 0;
  SourceLocation faces_where;
};

// The vertices (moved out: the arrays are used once), edges and faces as a WireMesh's parts;
// `dim` is the scene's. Throws InputError as above.
struct CheckedMeshArrays {
  Eigen::MatrixXd vertices;
  std::optional<std::vector<Edge>> edges;
  std::optional<PolygonList> faces;
};
CheckedMeshArrays take_mesh_arrays(MeshArrays& arrays, int dim);

}  // namespace ndr
