#include <ndrender/core/error.h>
#include <ndrender/geometry/cross_polytope.h>

namespace ndr {

MeshSize cross_polytope_size(int n) { return {2.0 * n, 2.0 * n * (n - 1)}; }

WireMesh make_cross_polytope(int n) {
  NDR_DCHECK(n >= 1);
  WireMesh mesh;
  mesh.vertices = Eigen::MatrixXd::Zero(n, 2 * n);
  for (int k = 0; k < n; ++k) {
    mesh.vertices(k, 2 * k) = 1;
    mesh.vertices(k, 2 * k + 1) = -1;
  }
  for (int a = 0; a < 2 * n; ++a)
    for (int b = a + 1; b < 2 * n; ++b)
      if (b != (a ^ 1))
        mesh.edges.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
  return mesh;
}

}  // namespace ndr
