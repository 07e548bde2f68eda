#include <ndrender/geometry/shortest_edges.h>

#include <limits>

namespace ndr {

std::vector<Edge> shortest_edges(const Eigen::MatrixXd& vertices, double relative_tolerance) {
  const Eigen::Index count = vertices.cols();
  double d_min = std::numeric_limits<double>::infinity();
  for (Eigen::Index a = 0; a < count; ++a)
    for (Eigen::Index b = a + 1; b < count; ++b) {
      const double d = (vertices.col(a) - vertices.col(b)).norm();
      // Coincident vertices (d == 0) are not edges; they do not set the edge length either.
      if (d > 0 && d < d_min) d_min = d;
    }
  std::vector<Edge> edges;
  if (!(d_min < std::numeric_limits<double>::infinity())) return edges;
  const double slack = relative_tolerance * d_min;
  for (Eigen::Index a = 0; a < count; ++a)
    for (Eigen::Index b = a + 1; b < count; ++b) {
      const double d = (vertices.col(a) - vertices.col(b)).norm();
      if (d > 0 && std::abs(d - d_min) <= slack)
        edges.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
    }
  return edges;
}

}  // namespace ndr
