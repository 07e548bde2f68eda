#pragma once
// FacetCulling: "cull": "back" — the facets of an object that face away from the eye are not
// drawn (renderer/math/README.md §9).
//
// Facets are a 3-D object's 2-faces and a 4-D object's cells (3-faces: mesh.cells). Facet F has
// the centroid g_F of its distinct vertices and the outward unit normal N_F of the hyperplane
// through them (in the object's own frame: the left singular vector of the centred vertices for
// their smallest singular value, turned away from the centroid c of all the object's vertices,
// which lies inside a convex polytope). In view space (view_from_object: x ↦ L·x + o) the
// facet's point is L·g_F + o and its normal L⁻ᵀ·N_F. The eye of the first projection step sits
// at e = −d₁·ê_n (ProjectionChain), or at infinity along −ê_n for an orthographic camera. F faces
// the eye, and is drawn, when
//
//   (L⁻ᵀ·N_F)·(e − (L·g_F + o)) > 0     (perspective)      (L⁻ᵀ·N_F)·(−ê_n) > 0   (orthographic);
//
// a facet seen edge-on (= 0) is culled. What else is drawn: a face, an edge or a vertex dot that
// belongs to at least one drawn facet — a face to the cells that list it (in 3-D: a face is its
// own facet), an edge to the faces whose corners it joins (two consecutive corners), a vertex to
// the faces that have it as a corner. Everything else of the object (its other faces, edges and
// dots, and edges that lie on no face) is not drawn. A 4-cube seen with the eye on an axis draws
// 1 of its 8 cells (6 squares, 12 edges, 8 vertices); with the eye along a diagonal (d, d, d, d),
// d > ½, of its own frame it draws 4 (18 squares, 28 edges, 15 vertices).

#include <ndrender/geometry/wire_mesh.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/projection/view_transform.h>

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace ndr {

class FacetCulling {
 public:
  FacetCulling() = default;
  // The facets of `mesh` (its faces when dim = 3, its cells when dim = 4; faces and cells built)
  // and which faces, edges and vertices belong to each: fixed for the animation.
  FacetCulling(const WireMesh& mesh, int dim);

  // Decides which facets face the eye with the object at `view_from_object`, and so which faces,
  // edges and vertices are drawn.
  void update(const AffineMap& view_from_object, const ProjectionChain& chain);

  std::size_t facet_count() const { return facet_drawn_.size(); }
  bool facet_drawn(std::size_t facet) const { return facet_drawn_[facet] != 0; }
  std::size_t drawn_facets() const;
  bool face_drawn(std::size_t face) const { return face_drawn_[face] != 0; }
  bool edge_drawn(std::size_t edge) const { return edge_drawn_[edge] != 0; }
  bool vertex_drawn(std::size_t vertex) const { return vertex_drawn_[vertex] != 0; }

 private:
  Eigen::MatrixXd normals_, centroids_;  // n × facets, in the object's frame
  PolygonList facet_faces_;              // facet → its faces
  PolygonList face_edges_;               // face → its edges
  PolygonList face_corners_;             // face → its corners
  std::vector<std::uint8_t> facet_drawn_, face_drawn_, edge_drawn_, vertex_drawn_;
};

}  // namespace ndr
