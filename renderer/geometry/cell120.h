#pragma once
// Cell120: the 120-cell, the regular 4-polytope with 600 vertices and 1200 edges (720 pentagons,
// 120 dodecahedral cells). Standard coordinates (circumradius 2√2), with φ = (1+√5)/2:
//   all permutations of (0, 0, ±2, ±2), (±1, ±1, ±1, ±√5), (±φ⁻², ±φ, ±φ, ±φ), (±φ⁻¹, ±φ⁻¹, ±φ⁻¹,
//   ±φ²); even permutations of (0, ±φ⁻², ±1, ±φ²), (0, ±φ⁻¹, ±φ, ±√5), (±φ⁻¹, ±1, ±φ, ±2);
// scaled by 1/(2√2) to circumradius 1. Edges: shortest_edges().

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

WireMesh make_120_cell();

}  // namespace ndr
