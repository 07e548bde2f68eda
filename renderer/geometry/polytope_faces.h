#pragma once
// PolytopeFaces: the 2-faces and the 3-faces (cells) of the generated polytopes, as the
// WireMesh::faces and WireMesh::cells polygon lists, and their counts before they are built.
//
// They are not built with the vertices and edges (make_hypercube() and the others leave them
// empty), because most scenes draw only edges and a 20-cube has 50 million squares: the scene
// builder builds them when an object draws them, after face_size() has been checked against the
// cost model (scene/scene_limits.h); an exporter asks for them with ensure_faces()
// (scene/object_faces.h).
//
// What each shape gets (f₂ faces, f₃ cells):
//   hypercube       f₂ = C(n,2)·2ⁿ⁻² squares: for every pair of axes i < j (in lexicographic
//                   order) and every vertex v with bits i and j clear (increasing v), the square
//                   v, v+2ⁱ, v+2ⁱ+2ʲ, v+2ʲ. f₃ = C(n,3)·2ⁿ⁻³ cubes, for every triple i < j < k
//                   and vertex v with those bits clear, its six squares.
//   simplex         f₂ = C(n+1,3) triangles (every triple of vertices), f₃ = C(n+1,4)
//                   tetrahedra, each the four triangles of a quadruple.
//   cross-polytope  f₂ = 8·C(n,3) triangles (the triples without an opposite pair), f₃ = 16·C(n,4)
//                   tetrahedra; in 3-D the one cell is the octahedron, in 2-D the one face the
//                   square.
//   24-cell         96 triangles, 24 octahedra.    600-cell  1200 triangles, 600 tetrahedra.
//   120-cell        720 pentagons, 120 dodecahedra.
// The triangles of the simplicial shapes are the 3-cliques of the edge graph (listed edge by
// edge, the third vertex increasing), their tetrahedra its 4-cliques. The 120-cell's pentagons are
// the 5-cycles through each pair of edges at a vertex (its girth is 5 and each such pair lies in
// exactly one pentagon). The 24-cell's and 120-cell's cells are found as supporting hyperplanes:
// the 3-flat through two faces that share an edge bounds a cell when every vertex lies on one
// side of it; the cell is every face in that flat.

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

// The generated shapes that have faces and cells (the others take theirs from files).
enum class FacedShape { kNone, kHypercube, kSimplex, kCrossPolytope, kCell24, kCell120, kCell600 };

// Counts before building, in doubles as MeshSize (a 40-cube's squares still have a number).
struct FaceSize {
  double faces = 0, face_corners = 0;  // polygons and the vertex indices they list
  double cells = 0, cell_faces = 0;    // cells and the face indices they list
};
FaceSize face_size(FacedShape shape, int n);

// Fills mesh.faces, and with `cells` also mesh.cells, of the mesh that make_<shape>(n) returned
// (its vertex numbering and, for the 4-D polytopes, its coordinates, in any scale). Precondition:
// face_size(shape, n) has been checked against the limits.
void build_polytope_faces(WireMesh& mesh, FacedShape shape, bool cells);

}  // namespace ndr
