#include "geometry/hypercube.h"

#include <cmath>

#include "core/error.h"

namespace ndr {

MeshSize hypercube_size(int n) {
  const double v = std::ldexp(1.0, n);
  return {v, n * v / 2};
}

WireMesh make_hypercube(int n) {
  NDR_DCHECK(n >= 1 && n <= kMaxHypercubeDim);
  const std::uint64_t count = std::uint64_t{1} << n;
  const double c = 1.0 / std::sqrt(static_cast<double>(n));  // circumradius 1
  WireMesh mesh;
  mesh.vertices.resize(n, static_cast<Eigen::Index>(count));
  mesh.edges.reserve(static_cast<std::size_t>(count / 2 * n));
  for (std::uint64_t v = 0; v < count; ++v) {
    for (int k = 0; k < n; ++k) {
      const bool set = (v >> k) & 1u;
      mesh.vertices(k, static_cast<Eigen::Index>(v)) = set ? c : -c;
      if (!set)
        mesh.edges.push_back({static_cast<std::uint32_t>(v),
                              static_cast<std::uint32_t>(v | (std::uint64_t{1} << k))});
    }
  }
  return mesh;
}

}  // namespace ndr
