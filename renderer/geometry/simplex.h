#pragma once
// Simplex: the regular n-simplex, n+1 vertices centred at the origin with circumradius 1, every
// pair joined by an edge (C(n+1, 2) edges, length √(2(n+1)/n)).
//
// Construction: the basis vectors e₁ … eₙ and the point a·(1, …, 1) with a = (1 − √(n+1))/n are
// pairwise at distance √2; subtract their centroid and scale to radius 1. Vertex k < n lies along
// e_k (before centring); vertex n is the extra point.

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

MeshSize simplex_size(int n);
WireMesh make_simplex(int n);  // n ≥ 1

}  // namespace ndr
