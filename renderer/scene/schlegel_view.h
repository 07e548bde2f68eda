#pragma once
// SchlegelViewBuilder: the camera's "schlegel" (scenes/README.md, Schlegel diagrams; maths notes
// §15) → Camera::schlegel and the first projection step.
//
// Facet k of the object (geometry/polytope_facets.h), with outward unit normal u, vertices V_k
// and centroid c, all in the world at the object's pose of frame 0; g is the centroid of all the
// object's vertices, a = u·(c − g) the facet's height above it.
//   The eye: E = c + ε·u, just outside the facet on its normal, with
//     ε = min(a, ½·ε_max),  ε_max = min over the other facets j with u_j·u > 0 of
//                                   (h_j − u_j·c)/(u_j·u),
//   the height at which the line c + t·u leaves facet j's half-space (h_j its offset). Half of it
//   keeps the eye beyond facet k's hyperplane alone, so every other facet is seen through facet k;
//   the bound a keeps the diagram's depth (for the 4-cube, whose line never leaves another
//   half-space, the far cell is then a third of the near one).
//   The frame: the camera's base pose is the rotation S = [B, −u] (B = orthonormal_complement of
//   −u, det S = +1) and the origin o = c − a·u, so that in view coordinates the facet's centroid is
//   at y = −a·e_n and the eye at −(a + ε)·e_n: the first step's eye distance is d = a + ε, and its
//   focal length f = ε/ρ (ρ the largest |v − c| over the facet's vertices) maps the facet onto a
//   polytope of circumradius 1, which the later steps (the camera's own f and d) then take on to
//   2-D. The framing fits the facet (projection/framing.h). The camera's keys and spin turn the
//   view in this frame (view_transform.h): planes among the first n − 1 axes turn the diagram
//   about the eye's axis.
// The object's later motion moves it relative to the eye, which stays where frame 0 put it.

#include <ndrender/scene/build_state.h>
#include <ndrender/scene/scene.h>

namespace ndr {

// Sets scene.camera.schlegel and scene.camera.steps[0] when the camera has "schlegel"; needs the
// built objects and camera.
void build_schlegel_view(BuildState& state, const CameraDescription& cd, Scene& scene);

}  // namespace ndr
