#pragma once
// FrameGeometry: one frame's projected geometry for every object, in pixels:
//
//   pixel = pixel_from_image ∘ image2_from_view ∘ view_from_object(t) (v)
//           (framing.h)        (projection_chain.h)  (view_transform.h: camera ∘ pose(t) ∘
//           Gaussian(t))
//
// Only the vertices are stored (position, depth, and whether they are in front of every eye).
// Edges are projected one at a time by edge(): an edge whose two ends are in front is the
// segment between their images (a perspective step maps a segment in front of the eye to a
// segment); an edge with an end behind some eye goes back through the chain from view space and
// is clipped there (ProjectionChain::project_segment). No per-edge storage, so a 20-cube's
// ten million edges cost nothing beyond the mesh itself. Faces are projected alike by face(): the
// polygon of the corners' images when every corner is in front, else clipped in view space
// (ProjectionChain::project_polygon).
//
// What each object draws is its DrawnMesh (drawn_mesh.h): its own mesh, or a sliced object's
// section at t. Edges and faces are numbered in that mesh (mesh(object)).

#include <ndrender/projection/drawn_mesh.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/projection/view_transform.h>
#include <ndrender/scene/scene.h>

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <vector>

namespace ndr {

struct PixelPoint {
  double x = 0, y = 0;  // pixels
  double depth = 0;     // ProjectionChain's depth (Σ of the removed coordinates)
};

struct PixelVertex {
  PixelPoint point;
  bool visible = false;  // false: behind an eye at some step (point is meaningless)
};

struct PixelSegment {
  PixelPoint a, b;
};

class FrameGeometry {
 public:
  // Projects every object's vertices at time t, on up to `threads` threads (≤ 0: every core;
  // the same points for any count, mesh_projection.h). Reuses the buffers of the previous call.
  // With `affine_points` and an orthographic chain, the vertices of a mesh of points only (no
  // edge, no face) go through one 3 × n affine map instead (pixel x, y and depth: the chain's
  // orthographic_map composed with view_from_object and the framing), equal up to rounding.
  void compute(const Scene& scene, const ProjectionChain& chain, const Framing& framing, double t,
               int threads = 1, bool affine_points = false);

  std::span<const PixelVertex> vertices(int object) const { return objects_[object].vertices; }
  const AffineMap& view_from_object(int object) const {
    return objects_[object].drawn.view_from_mesh;
  }
  // What the object draws this frame, and whether it is a section (drawn in the style's colours).
  const WireMesh& mesh(int object) const { return *objects_[object].drawn.mesh; }
  bool sectioned(int object) const { return objects_[object].drawn.sectioned; }
  // Per vertex of a sliced point set: its opacity factor (empty: 1 for every vertex).
  std::span<const float> fade(int object) const { return objects_[object].drawn.fade; }

  // Edge `edge` of `object` in pixels: its part in front of every eye, or nullopt if none.
  // `scratch` is reused between calls (only edges that cross an eye's near plane need it).
  std::optional<PixelSegment> edge(const Scene& scene, const ProjectionChain& chain,
                                   const Framing& framing, int object, std::size_t edge,
                                   std::vector<double>& scratch) const {
    (void)scene;
    const Edge& e = mesh(object).edges[edge];
    const PixelVertex& a = objects_[object].vertices[e[0]];
    const PixelVertex& b = objects_[object].vertices[e[1]];
    if (a.visible && b.visible) return PixelSegment{a.point, b.point};
    return clip_edge(mesh(object), chain, framing, object, e[0], e[1], scratch);
  }

  // Face `face` of `object` (mesh.faces) in pixels, into `out` (cleared first): its part in front
  // of every eye, empty if none. `scratch`, `view` and `image` are reused between calls. With a
  // stereographic chain: the polygon of its sides' curves (arc_curve.h), when every corner has an
  // image (faces near the pole are left out); it may be slightly non-convex, and the rasteriser
  // fills it as the intersection of its sides' half-planes (face_rasterizer.h).
  void face(const Scene& scene, const ProjectionChain& chain, const Framing& framing, int object,
            std::size_t face, std::vector<double>& scratch, std::vector<double>& view,
            std::vector<ProjectedPoint>& image, std::vector<PixelPoint>& out) const;

 private:
  // A face's boundary under a stereographic chain: its sides' curves.
  void curved_face(const ProjectionChain& chain, const Framing& framing, int object,
                   std::size_t face, std::vector<double>& scratch,
                   std::vector<PixelPoint>& out) const;
  // The edge a–b of which at least one end is behind an eye: clipped in view space.
  std::optional<PixelSegment> clip_edge(const WireMesh& mesh, const ProjectionChain& chain,
                                        const Framing& framing, int object, std::uint32_t a,
                                        std::uint32_t b, std::vector<double>& scratch) const;

  struct ObjectGeometry {
    DrawnMesh drawn;
    std::vector<PixelVertex> vertices;
  };
  std::vector<ObjectGeometry> objects_;
  mutable std::vector<PixelSegment> face_pieces_;  // curved_face's scratch
};

}  // namespace ndr
