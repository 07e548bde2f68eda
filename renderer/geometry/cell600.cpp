#include <ndrender/geometry/cell600.h>
#include <ndrender/geometry/even_permutations.h>
#include <ndrender/geometry/shortest_edges.h>

#include <cmath>

namespace ndr {

WireMesh make_600_cell() {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector4d> points;
  append_signed_permutations({1, 0, 0, 0}, false, points);
  append_signed_permutations({0.5, 0.5, 0.5, 0.5}, false, points);
  append_signed_permutations({phi / 2, 0.5, 0.5 / phi, 0}, true, points);
  WireMesh mesh;
  mesh.vertices.resize(4, static_cast<Eigen::Index>(points.size()));
  for (std::size_t v = 0; v < points.size(); ++v)
    mesh.vertices.col(static_cast<Eigen::Index>(v)) = points[v];
  mesh.edges = shortest_edges(mesh.vertices);
  return mesh;
}

}  // namespace ndr
