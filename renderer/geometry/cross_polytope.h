#pragma once
// CrossPolytope: the n-orthoplex, the 2n points ±e_k (circumradius 1). Vertex 2k is +e_k, vertex
// 2k+1 is −e_k. Every pair of vertices is joined except the opposite pairs: 2n(n−1) edges of
// length √2.

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

MeshSize cross_polytope_size(int n);
WireMesh make_cross_polytope(int n);  // n ≥ 1

}  // namespace ndr
