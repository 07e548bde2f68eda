#pragma once
// Hypercube: the n-cube {−1, +1}ⁿ scaled to circumradius 1, i.e. the vertices (±1/√n, …, ±1/√n),
// edge length 2/√n.
//
// Vertex v has coordinate k positive when bit k of v is set (vertex 0 is (−1, …, −1)/√n, vertex
// 2ⁿ−1 is (+1, …, +1)/√n). Edges join the vertices that differ in one bit: 2ⁿ vertices and
// n·2ⁿ⁻¹ edges, listed vertex by vertex, bit by bit (edge (v, v | 2ᵏ) for every v with bit k
// clear).

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

constexpr int kMaxHypercubeDim = 31;  // vertex indices are 32-bit

MeshSize hypercube_size(int n);  // 2ⁿ vertices, n·2ⁿ⁻¹ edges (any n ≥ 1; no allocation)
// 1 ≤ n ≤ kMaxHypercubeDim. Filled on `threads` threads (≤ 0: every core) in chunks of 2^14
// vertices, so a 20-cube's 250 MB are written (and first touched) in parallel; smaller cubes are
// one chunk. The mesh is the same for any thread count.
WireMesh make_hypercube(int n, int threads = 0);

}  // namespace ndr
