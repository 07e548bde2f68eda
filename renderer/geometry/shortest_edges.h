#pragma once
// shortest_edges: the edges of a vertex-transitive polytope given only its vertices — every pair
// of vertices whose distance is the smallest non-zero distance in the set (within a relative
// tolerance). For the regular 4-D polytopes this is exactly the edge graph, because their edges
// are the shortest vertex-to-vertex segments.
//
// O(V²) distance tests; meant for the few hundred vertices of the 24-, 120- and 600-cell.

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

// relative_tolerance: a pair is an edge when |d − d_min| ≤ relative_tolerance · d_min.
std::vector<Edge> shortest_edges(const Eigen::MatrixXd& vertices, double relative_tolerance = 1e-9);

}  // namespace ndr
