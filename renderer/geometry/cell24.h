#pragma once
// Cell24: the 24-cell, the regular 4-polytope with 24 vertices and 96 edges (and 96 triangles,
// 24 octahedral cells). Vertices: all permutations of (±1, ±1, 0, 0), scaled by 1/√2 to
// circumradius 1; the edge length then equals the circumradius, 1. Edges: shortest_edges().

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

WireMesh make_24_cell();

}  // namespace ndr
