#include <ndrender/geometry/cell120.h>
#include <ndrender/geometry/even_permutations.h>
#include <ndrender/geometry/shortest_edges.h>

#include <cmath>

namespace ndr {

WireMesh make_120_cell() {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  const double s5 = std::sqrt(5.0);
  std::vector<Eigen::Vector4d> points;
  append_signed_permutations({0, 0, 2, 2}, false, points);
  append_signed_permutations({1, 1, 1, s5}, false, points);
  append_signed_permutations({1 / (phi * phi), phi, phi, phi}, false, points);
  append_signed_permutations({1 / phi, 1 / phi, 1 / phi, phi * phi}, false, points);
  append_signed_permutations({0, 1 / (phi * phi), 1, phi * phi}, true, points);
  append_signed_permutations({0, 1 / phi, phi, s5}, true, points);
  append_signed_permutations({1 / phi, 1, phi, 2}, true, points);
  WireMesh mesh;
  mesh.vertices.resize(4, static_cast<Eigen::Index>(points.size()));
  const double scale = 1 / (2 * std::sqrt(2.0));
  for (std::size_t v = 0; v < points.size(); ++v)
    mesh.vertices.col(static_cast<Eigen::Index>(v)) = scale * points[v];
  mesh.edges = shortest_edges(mesh.vertices);
  return mesh;
}

}  // namespace ndr
