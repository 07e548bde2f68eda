#pragma once
// PolytopeFacets: the facets ((n−1)-faces) of a polytope, each as its vertices and its supporting
// hyperplane {x : u·x = h} with the outward unit normal u, numbered as the Schlegel view's
// "facet" counts them (scenes/README.md, Schlegel diagrams):
//
//   hypercube       2n facets: facet 2k where coordinate k is positive (the vertices with bit k
//                   set, u = +e_k), facet 2k + 1 where it is negative (u = −e_k).
//   simplex         n + 1 facets: facet k is opposite vertex k (u along g − v_k, g the centroid).
//   cross-polytope  2ⁿ facets: facet m holds +e_i where bit i of m is set and −e_i where it is
//                   clear (u = Σ ±e_i/√n), so facet m is dual to the n-cube's vertex m.
//   4-D meshes with cells (the 24-, 120- and 600-cell, an OFF file's cells): facet k is cell k,
//                   its vertices those of its faces; u is the unit vector orthogonal to the cell's
//                   affine span (Gram–Schmidt on its vertices less their centroid c), pointing
//                   away from the centroid g of all the vertices.
// Everything is in the mesh's own frame and coordinates (after its scale).

#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/geometry/wire_mesh.h>

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace ndr {

struct Facet {
  std::vector<std::uint32_t> vertices;  // ascending
  Eigen::VectorXd normal;               // outward, unit
  double offset = 0;                    // h: u·v = h for its vertices
};

// The number of facets, as a double (a 64-orthoplex has 2⁶⁴); 0 when the mesh's facets are not
// known (a mesh or an OFF file without cells, or not in 4-D).
double facet_count(FacedShape shape, const WireMesh& mesh);
// Facet k < facet_count(shape, mesh). A 4-D shape's cells must be built.
Facet polytope_facet(FacedShape shape, const WireMesh& mesh, std::size_t k);

}  // namespace ndr
