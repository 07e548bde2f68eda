#pragma once
// Triangulation of one planar polygon of an n-D mesh (a 2-face), for exports whose viewers draw
// only triangles (glTF TRIANGLES, POV-Ray mesh2).
//
// The polygon is given by its k ≥ 3 corners in cyclic order, the columns of an n×k matrix
// (n ≥ 2), in the object's own frame. It is triangulated there, once, and the same triangles are
// used at every frame: every step of the projection chain is a central projection, which maps a
// plane to a plane and keeps a polygon in front of the eye simple (and convex if it was), so a
// triangulation of the n-D polygon stays one of its projection.
//
//  - Convex corners (every turn the same way): a fan from corner 0, k − 2 triangles.
//  - Otherwise ear clipping (D. Eberly, "Triangulation by Ear Clipping", Geometric Tools, 2002):
//    repeatedly cut off a convex corner whose triangle holds no other corner (not even on its
//    border); O(k³) at worst,
//    fine for the faces of OFF files (k is small).
// The polygon's plane is spanned by the two leading left singular vectors of its centred corners
// (an SVD), so the 2-D coordinates are exact for a planar polygon and a least-squares fit for a
// slightly warped one. A degenerate polygon (all corners on a line) gets the fan: zero-area
// triangles that draw nothing.

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

namespace ndr {

using Triangle = std::array<std::uint32_t, 3>;

// k − 2 triangles of corner indices 0 … k−1 (none for k < 3).
std::vector<Triangle> triangulate_polygon(const Eigen::MatrixXd& corners);

}  // namespace ndr
