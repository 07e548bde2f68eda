#pragma once
// DrawnMesh: what an object draws in one frame, and the map of its coordinates to the view:
//
//   an object without a slice   its own mesh, through view_from_object(t) (view_transform.h);
//   a sliced object             its section by the hyperplane H(t) of its slice (scene.h,
//                               ObjectSlice), drawn in place in n-D, so the projection chain and
//                               everything after it are unchanged (maths notes §13):
//     H is given in the world; in the object's frame (pose world = R·p + T) it is
//     {p : (Rᵀn)·p = d − n·T}, so the cut works on the mesh as stored;
//     polytopes and meshes   the exact section (geometry/polytope_section.h), through the pose;
//     Gaussians              the conditional Gaussian's ellipsoid in H (math/gaussian_slice.h) at
//                            k′ = √(k² − (d − μ_s)²/σ_ss) standard deviations for the object's k
//                            (sigma): the (n−1)-D template u ↦ d·u_H + B(μ_c + E_c·diag(k′√λ_c)·u)
//                            (nothing when k′² ≤ 0: H misses the ellipsoid);
//     point sets             the points within `thickness` of H, with `fade` at the opacity
//                            1 − |u·p − d|/thickness;
//   a slice tour's point set   its points at opacity 1 within `thickness` of the affine plane
//                            anchor + span F(t) (F the projection frame, scene/scene_pose.h):
//                            ‖(I − FFᵀ)(p − anchor)‖ ≤ thickness; the others at outside_opacity.
// Per-element colours (edge_colors, vertex_colors, face_colors) belong to the object's own mesh:
// a section (`sectioned`) is drawn in the style's colours. A point set keeps its mesh and its
// colours.

#include <ndrender/geometry/polytope_section.h>
#include <ndrender/projection/view_transform.h>
#include <ndrender/scene/scene.h>

#include <cstdint>
#include <vector>

namespace ndr {

struct DrawnMesh {
  const WireMesh* mesh = nullptr;  // the object's mesh, `section`, or the slice's template
  AffineMap view_from_mesh;
  bool sectioned = false;   // not the object's own elements: the style's colours
  std::vector<float> fade;  // per vertex of a sliced point set: opacity factor, 0: hidden
  WireMesh section;         // storage of a polytope's or mesh's section
  SectionScratch scratch;
};

// The object's drawn mesh at time t into `out` (its buffers reused); with kWorld, view_from_mesh
// leaves out the camera (world coordinates, for `export off`).
void compute_drawn_mesh(const Scene& scene, const SceneObject& object, double t, DrawnMesh& out,
                        CoordinateFrame frame = CoordinateFrame::kView);

// The most edges and vertices the object draws in any frame (its mesh's, or its section's bound):
// the draw items' numbering (raster/draw_list.h).
struct DrawnCapacity {
  std::size_t edges = 0, vertices = 0;
};
DrawnCapacity drawn_capacity(const SceneObject& object);

}  // namespace ndr
