#pragma once
// View3d: the scene through the projection chain stopped at 3-D (method.md §3, eqs. 14–15 without
// the last step 3 → 2), for exports whose viewer performs the last step itself: glTF viewers and
// POV-Ray's camera. It reuses the rasteriser's own stages — view_from_object (view_transform.h),
// ProjectionChain::project_to_3d_in_place, fit_framing and depth_cued_color — so the export is the
// same picture as `ndrender render`, never a second pipeline:
//
//   view3(v, t) = chain_{n→3}( view_from_object(t) · v )  = (y_1, y_2, y_3)
//   depth(v, t) = Σ_{i>3} (y_i + d_i) + (y_3 + d_3)       (the rasteriser's full depth, so the
//                                                          depth cue is the rasteriser's too)
//   last step:   x' = f_3·y_1/(y_3 + d_3), y' = f_3·y_2/(y_3 + d_3)   (orthographic: x' = f_3·y_1)
//
// A 2-D scene has no step: view3 = (y_1, y_2, 0) and the last step is the identity (orthographic,
// f = 1). A 3-D scene has only the last step. A vertex behind one of the eyes of steps n … 4 has
// no 3-D place (nullopt).
//
// A Schlegel camera is exported like any other (its eye is the first step's, view_transform.h).
// A sliced object (its section changes from frame to frame) and a stereographic camera (its edges
// are arcs) are refused with an InputError.

#include <ndrender/export/pov_camera.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/scene/scene.h>

#include <Eigen/Dense>
#include <optional>
#include <vector>

namespace ndr {

struct View3dPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // (y_1, y_2, y_3)
  double depth = 0;                             // full depth, as the rasteriser's
};

class View3d {
 public:
  explicit View3d(const Scene& scene);

  const Scene& scene() const { return scene_; }
  const ProjectionChain& chain() const { return chain_; }
  const Framing& framing() const { return framing_; }  // the rasteriser's framing (fit_framing)
  const PovLastStep& last_step() const { return last_; }
  PovImageFraming image_framing() const;

  // Every vertex of `object` at time t (frames).
  void vertices(int object, double t, std::vector<std::optional<View3dPoint>>& out) const;
  // Any points of the object's frame (n×P, e.g. cell-shrunk copies of its vertices) at time t.
  void points(int object, double t, const Eigen::MatrixXd& in,
              std::vector<std::optional<View3dPoint>>& out) const;
  // One mesh vertex at time t.
  std::optional<View3dPoint> vertex(int object, std::uint32_t v, double t) const;

  // The rasteriser's depth-cued colour at a depth, straight (not premultiplied): rgb, alpha.
  Eigen::Vector4f cued_colour(const LinearRgb& base, const ObjectStyle& style, double depth) const;

 private:
  std::optional<View3dPoint> to_3d(std::vector<double>& y) const;

  const Scene& scene_;
  ProjectionChain chain_;
  Framing framing_;
  PovLastStep last_;
};

}  // namespace ndr
