#pragma once
// ShrunkCells: the cells of a polytope as separate polyhedra, each shrunk toward its centroid, so
// that the structure between them shows (as Stella4D and polytope papers draw cells).
//
// Cell c with distinct vertices V_c and centroid g_c = mean(V_c) becomes its own copy of them,
//   v' = g_c + (1 − s)·(v − g_c),   0 ≤ s < 1,
// with its own faces (the polytope's faces of the cell, on the copies), its edges (the sides of
// those faces, once each) and one cell (its faces). The centroid is taken in the object's own
// n-D frame, before any pose or projection, so a shrunk cell stays a similar copy of the cell in
// every frame. With s = 0 the cells touch, and a face shared by two cells is drawn twice.

#include <ndrender/geometry/wire_mesh.h>

#include <span>
#include <vector>

namespace ndr {

struct ShrunkCells {
  WireMesh mesh;                         // the cells side by side
  std::vector<std::uint32_t> face_cell;  // per face of mesh: the index of its cell in the source
};

// `cells`: which of mesh.cells to keep, in that order. Precondition: mesh.cells index mesh.faces,
// every index in `cells` < mesh.cells.size(), 0 ≤ shrink < 1.
ShrunkCells shrink_cells(const WireMesh& mesh, std::span<const std::uint32_t> cells, double shrink);

}  // namespace ndr
