#include <ndrender/core/error.h>
#include <ndrender/geometry/explicit_mesh.h>

namespace ndr {

std::optional<EdgeProblem> find_edge_problem(const std::vector<Edge>& edges,
                                             std::size_t vertex_count) {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (int end = 0; end < 2; ++end)
      if (edges[e][end] >= vertex_count)
        return EdgeProblem{e, end,
                           "vertex index " + std::to_string(edges[e][end]) +
                               " is out of range; expected 0 … " +
                               std::to_string(vertex_count == 0 ? 0 : vertex_count - 1) +
                               " (there are " + std::to_string(vertex_count) + " vertices)"};
    if (edges[e][0] == edges[e][1])
      return EdgeProblem{e, -1,
                         "edge joins vertex " + std::to_string(edges[e][0]) +
                             " to itself; expected two different vertices"};
  }
  return std::nullopt;
}

WireMesh make_explicit_mesh(Eigen::MatrixXd vertices, std::vector<Edge> edges) {
  NDR_DCHECK(!find_edge_problem(edges, static_cast<std::size_t>(vertices.cols())));
  return WireMesh{std::move(vertices), std::move(edges), {}, {}};
}

}  // namespace ndr
