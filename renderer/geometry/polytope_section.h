#pragma once
// PolytopeSection: the section of a polytope (or of a mesh with faces) by a hyperplane
// H = {x : u·x = d}, exactly, from its face lattice (maths notes §13):
//
//   vertices  the vertices that lie on H (|u·v − d| ≤ τ) and the points where a segment crosses H
//             strictly (its ends on opposite sides beyond τ): a + t(b − a), t = s_a/(s_a − s_b),
//             s = u·x − d. Each is one section vertex, so a vertex on H is never doubled by the
//             edges through it. The segments are the edges and the sides of the faces.
//   edges     one per 2-face that meets H in a segment: its boundary, walked in cyclic order,
//             meets H in its corners on H and its crossing sides; a convex face gives two points,
//             joined by a section edge. A face lying in H gives its sides. (A non-convex face from
//             a file can give more: they are sorted along the line and joined in pairs.)
//             Duplicates (a side of a face in H, shared by the face beside it) are removed.
//   faces     one per 3-face (cell) that meets H in a polygon: the section edges of the cell's
//             faces form one cycle, which is the polygon; and every 2-face that lies in H.
//             Duplicates (the same vertices) are removed.
//
// τ = 1e-9 · the largest |coordinate| of the mesh (at least 1e-300): a vertex closer to H than
// that counts as on it, so that a cut through vertices (the 4-cube at right angles to
// (1, 1, 1, 1) through its centre meets 6 vertices and crosses no edge) gives each vertex once and
// no sliver edges. The section lies in H in n-D and keeps the object's frame: it is drawn in place
// through the same projection chain.
//
// SectionTables is what the cut needs from the mesh and does not change from frame to frame (the
// distinct segments, each face's sides among them); polytope_section() reuses its scratch and
// output buffers from call to call.

#include <ndrender/geometry/wire_mesh.h>

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace ndr {

struct SectionTables {
  std::vector<Edge> segments;  // the edges and the faces' sides, each pair once
  PolygonList face_sides;      // per face: its sides, indices into segments
  double tolerance = 0;        // τ
  std::size_t face_count = 0, cell_count = 0;

  // An upper bound of the section's sizes, for the draw items' numbering.
  std::size_t most_vertices(const WireMesh& mesh) const {
    return static_cast<std::size_t>(mesh.vertices.cols()) + segments.size();
  }
  std::size_t most_edges() const { return segments.size() + face_count; }
};

SectionTables section_tables(const WireMesh& mesh);

struct SectionScratch {
  std::vector<double> distance;              // s per vertex
  std::vector<std::int8_t> side;             // −1, 0, +1 per vertex
  std::vector<std::uint32_t> vertex_point;   // per vertex on H: its section vertex
  std::vector<std::uint32_t> segment_point;  // per crossing segment: its section vertex
  std::vector<std::uint32_t> boundary;       // one face's points on H, in cyclic order
  std::vector<Edge> face_edges;              // per face, its section edges (flat, see face_first)
  std::vector<std::uint32_t> face_first;
  std::vector<Edge> cell_edges;
  std::vector<std::vector<std::uint32_t>> polygon_keys;  // sorted vertices of the faces so far
  std::vector<std::uint32_t> cycle;
};

// The section of `mesh` by {x : normal·x = offset} (|normal| = 1, in the mesh's frame) into `out`:
// its vertices (n × V′, on H), edges and faces (out.cells is left empty). `out` and `scratch`
// keep their storage from call to call.
void polytope_section(const WireMesh& mesh, const SectionTables& tables,
                      const Eigen::VectorXd& normal, double offset, SectionScratch& scratch,
                      WireMesh& out);

}  // namespace ndr
