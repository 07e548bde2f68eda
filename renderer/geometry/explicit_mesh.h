#pragma once
// ExplicitMesh: a wireframe given as plain lists — vertices (each n coordinates) and edges (pairs
// of 0-based vertex indices) — checked before it becomes a WireMesh.

#include <ndrender/geometry/wire_mesh.h>

#include <optional>
#include <string>
#include <vector>

namespace ndr {

struct EdgeProblem {
  std::size_t edge = 0;  // which edge of the list
  int end = 0;           // 0 or 1: which index; −1 when the edge as a whole is wrong
  std::string message;   // "…; expected …"
};

// The first edge whose indices are out of range or equal, or nothing when all are valid.
std::optional<EdgeProblem> find_edge_problem(const std::vector<Edge>& edges,
                                             std::size_t vertex_count);

// vertices: n×V. Precondition: !find_edge_problem(edges, V).
WireMesh make_explicit_mesh(Eigen::MatrixXd vertices, std::vector<Edge> edges);

}  // namespace ndr
