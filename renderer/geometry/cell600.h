#pragma once
// Cell600: the 600-cell, the regular 4-polytope with 120 vertices and 720 edges (1200 triangles,
// 600 tetrahedral cells). Its vertices are the 120 unit quaternions of the binary icosahedral
// group (circumradius 1), with φ = (1+√5)/2:
//   8 permutations of (±1, 0, 0, 0),
//   16 of (±½, ±½, ±½, ±½),
//   96 even permutations of ½·(±φ, ±1, ±1/φ, 0).
// The edge length is 1/φ. Edges: shortest_edges().

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

WireMesh make_600_cell();

}  // namespace ndr
