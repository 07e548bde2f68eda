#pragma once
// FaceLighting: lit faces ("face_shading"), renderer/math/README.md §10. A shade multiplies the
// colour of a face (its face_color or cell colour, before the depth cue), never its opacity:
//
//   shade = k_a + (1 − k_a)·max(0, N·L),   k_a = kAmbient,   L = kLight (unit, towards the light)
//
// in the 3-D space the projection chain reaches before its last step
// (ProjectionChain::project_to_3d_in_place; for a 3-D scene its view space): x to the right, y
// up, z away from the viewer, the last eye at (0, 0, −d). L = (−1, 1, −2)/√6 comes from the
// upper left, in front of the object, 35° off the line of sight. N is a unit normal turned
// towards the viewer, so each side of a face is lit as the side the viewer sees (two-sided
// lighting: a 4-D polytope's image has no outside):
//
//   flat    N = the face's normal: Newell's vector area of its corners in 3-D, normalised (the
//           plane's normal for a planar polygon, a least-squares one for the slightly bent image
//           of an n-D face), turned so that N·(E − p) ≥ 0, E the last eye, p the corners' mean
//           (orthographic last step: N_z ≤ 0). One shade per face.
//   smooth  per vertex, the sum of the vector areas of every face around it, each turned away
//           from the centroid of the object's 3-D image (outward), normalised; at each corner of
//           a face that vertex normal is turned to the face's own side (the sign that turns the
//           face's normal) and shaded; across the face the shade is the least-squares plane
//           through its corners' shades in the picture (face_rasterizer.h; exact for triangles),
//           clamped to [0, 1] — Gouraud shading.
//
// A face with fewer than three corners in front of the eyes before 3-D, or of no area there, is
// unlit (shade 1). A face clipped at a near plane is shaded flat (its corners changed). With
// dim 2 every face lies in the picture and faces the viewer: N = (0, 0, −1).

#include <ndrender/geometry/wire_mesh.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/projection/view_transform.h>

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

namespace ndr {

inline constexpr float kAmbient = 0.25f;
// Towards the light, unit: (−1, 1, −2)/√6.
inline const Eigen::Vector3d kLight = Eigen::Vector3d(-1.0, 1.0, -2.0).normalized();

// The shade of a unit normal N (turned towards the viewer) under kLight.
inline float lambert_shade(const Eigen::Vector3d& normal) {
  return kAmbient + (1.0f - kAmbient) * static_cast<float>(std::max(0.0, normal.dot(kLight)));
}

// One object's shades in one frame. flat[f]: face f's shade (flat), or the mean of its corners'
// (smooth); corners: with smooth, the shade at each corner of each face, in the order of
// mesh.faces (corners[mesh.faces.start[f] + i]), else empty.
struct FaceShades {
  std::vector<float> flat;
  std::vector<float> corners;
};

// The shades of `mesh`'s faces with the object at `view_from_object`; `smooth` picks the model.
// `scratch` holds the vertices' 3-D images between calls.
void shade_faces(const WireMesh& mesh, const AffineMap& view_from_object,
                 const ProjectionChain& chain, bool smooth, FaceShades& out,
                 std::vector<Eigen::Vector3d>& scratch);

}  // namespace ndr
