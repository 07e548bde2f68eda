#include <ndrender/core/error.h>
#include <ndrender/core/huge_pages.h>
#include <ndrender/core/parallel_for.h>
#include <ndrender/geometry/hypercube.h>

#include <algorithm>
#include <bit>
#include <cmath>

namespace ndr {

namespace {
// Vertices per chunk of the parallel fill: 2^kChunkBits (a 20-cube is 64 chunks).
constexpr int kChunkBits = 14;
}  // namespace

MeshSize hypercube_size(int n) {
  const double v = std::ldexp(1.0, n);
  return {v, n * v / 2};
}

WireMesh make_hypercube(int n, int threads) {
  NDR_DCHECK(n >= 1 && n <= kMaxHypercubeDim);
  const std::uint64_t count = std::uint64_t{1} << n;
  const double c = 1.0 / std::sqrt(static_cast<double>(n));  // circumradius 1
  WireMesh mesh;
  mesh.vertices.resize(n, static_cast<Eigen::Index>(count));  // not initialised: filled below
  advise_huge_pages(mesh.vertices.data(), sizeof(double) * mesh.vertices.size());
  const std::size_t edges = static_cast<std::size_t>(count / 2 * n);
  mesh.edges.reserve(edges);  // allocated, not yet touched: advised before resize zeroes it
  advise_huge_pages(mesh.edges.data(), sizeof(Edge) * edges);
  touch_pages(mesh.edges.data(), sizeof(Edge) * edges, threads);
  mesh.edges.resize(edges);
  // Chunk j is the vertices j·2^m … (j + 1)·2^m − 1 (m = min(n, kChunkBits)): their low m bits
  // take every value and their high bits are j's. Vertex v starts n − popcount(v) edges (one per
  // clear bit), so chunk j starts m·2^(m−1) + 2^m·(n − m − popcount(j)) of them, and its first
  // edge's index is the sum over the chunks before it. Every chunk writes its own vertices and
  // edges: the mesh is the same for any thread count.
  const int m = std::min(n, kChunkBits);
  const std::uint64_t chunk = std::uint64_t{1} << m;
  const std::uint64_t chunks = count / chunk;
  std::vector<std::uint64_t> first_edge(chunks + 1, 0);
  for (std::uint64_t j = 0; j < chunks; ++j) {
    const std::uint64_t low_clear = m * chunk / 2;
    const std::uint64_t high_clear = chunk * (n - m - std::popcount(j));
    first_edge[j + 1] = first_edge[j] + low_clear + high_clear;
  }
  NDR_DCHECK(first_edge[chunks] == mesh.edges.size());
  parallel_for(chunks, threads, nullptr, [&](std::size_t j, int) {
    Edge* edge = mesh.edges.data() + first_edge[j];
    for (std::uint64_t v = j * chunk; v < (j + 1) * chunk; ++v) {
      double* column = mesh.vertices.col(static_cast<Eigen::Index>(v)).data();
      for (int k = 0; k < n; ++k) {
        const bool set = (v >> k) & 1u;
        column[k] = set ? c : -c;
        if (!set)
          *edge++ = {static_cast<std::uint32_t>(v),
                     static_cast<std::uint32_t>(v | (std::uint64_t{1} << k))};
      }
    }
  });
  return mesh;
}

}  // namespace ndr
