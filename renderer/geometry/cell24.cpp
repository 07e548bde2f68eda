#include <ndrender/geometry/cell24.h>
#include <ndrender/geometry/shortest_edges.h>

#include <cmath>

namespace ndr {

WireMesh make_24_cell() {
  WireMesh mesh;
  mesh.vertices.resize(4, 24);
  int v = 0;
  const double c = 1.0 / std::sqrt(2.0);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      for (int s = 0; s < 4; ++s) {
        mesh.vertices.col(v).setZero();
        mesh.vertices(i, v) = (s & 1) ? -c : c;
        mesh.vertices(j, v) = (s & 2) ? -c : c;
        ++v;
      }
  mesh.edges = shortest_edges(mesh.vertices);
  return mesh;
}

}  // namespace ndr
