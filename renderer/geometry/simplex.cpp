#include <ndrender/core/error.h>
#include <ndrender/geometry/simplex.h>

#include <cmath>

namespace ndr {

MeshSize simplex_size(int n) { return {n + 1.0, (n + 1.0) * n / 2}; }

WireMesh make_simplex(int n) {
  NDR_DCHECK(n >= 1);
  WireMesh mesh;
  mesh.vertices = Eigen::MatrixXd::Zero(n, n + 1);
  mesh.vertices.leftCols(n).setIdentity();
  const double a = (1.0 - std::sqrt(n + 1.0)) / n;
  mesh.vertices.col(n).setConstant(a);
  const Eigen::VectorXd centroid = mesh.vertices.rowwise().mean();
  mesh.vertices.colwise() -= centroid;
  mesh.vertices /= mesh.vertices.col(0).norm();
  for (int i = 0; i <= n; ++i)
    for (int j = i + 1; j <= n; ++j)
      mesh.edges.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
  return mesh;
}

}  // namespace ndr
