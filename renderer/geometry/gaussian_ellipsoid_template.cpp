#include <ndrender/core/error.h>
#include <ndrender/geometry/gaussian_ellipsoid_template.h>

#include <cmath>
#include <numbers>

namespace ndr {

MeshSize gaussian_ellipsoid_template_size(int n, int segments) {
  const double planes = n * (n - 1) / 2.0;
  return {2.0 * n + planes * (segments - 4), n + planes * segments};
}

WireMesh make_gaussian_ellipsoid_template(int n, int segments) {
  NDR_DCHECK(n >= 1 && segments >= 4 && segments % 4 == 0);
  const MeshSize size = gaussian_ellipsoid_template_size(n, segments);
  WireMesh mesh;
  mesh.vertices = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(size.vertices));
  mesh.edges.reserve(static_cast<std::size_t>(size.edges));
  const auto axis_end = [](int k, bool negative) {
    return static_cast<std::uint32_t>(2 * k + (negative ? 1 : 0));
  };
  for (int k = 0; k < n; ++k) {
    mesh.vertices(k, 2 * k) = 1;
    mesh.vertices(k, 2 * k + 1) = -1;
    mesh.edges.push_back({axis_end(k, false), axis_end(k, true)});
  }
  std::uint32_t next = static_cast<std::uint32_t>(2 * n);
  const int quarter = segments / 4;
  std::vector<std::uint32_t> ring(static_cast<std::size_t>(segments));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      for (int m = 0; m < segments; ++m) {
        // The quarter turns land exactly on the axis ends: reuse those vertices, so the circle
        // and the axes meet without a seam.
        if (m % quarter == 0) {
          const int q = m / quarter;  // 0: +e_i, 1: +e_j, 2: −e_i, 3: −e_j
          ring[m] = axis_end(q % 2 == 0 ? i : j, q >= 2);
          continue;
        }
        const double a = 2 * std::numbers::pi * m / segments;
        mesh.vertices(i, next) = std::cos(a);
        mesh.vertices(j, next) = std::sin(a);
        ring[m] = next++;
      }
      for (int m = 0; m < segments; ++m) mesh.edges.push_back({ring[m], ring[(m + 1) % segments]});
    }
  NDR_DCHECK(next == mesh.vertices.cols());
  return mesh;
}

}  // namespace ndr
