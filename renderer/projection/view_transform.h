#pragma once
// view_from_object: the affine map that takes a mesh point of one object (its object frame) to
// the camera's view frame at time t, as one n×n matrix and an offset:
//
//   object_from_template(t): u ↦ μ(t) + E(t)·diag(s·√λ(t))·u   (Gaussian objects only, eqs.
//                                                              16-19; identity for the others)
//   world_from_object(t):    p ↦ R(t)·p + T(t)                 (the object's PosePath, eq. 13)
//   view_from_world(t):      x ↦ R_c(t)ᵀ·(x − T_c(t))          (the camera's PosePath)
//                            with a Schlegel view's base frame (S, o) (scene.h, SchlegelView)
//                            x ↦ R_c(t)ᵀ·(Sᵀ(x − o) − T_c(t)), the camera pose (S·R_c, o + S·T_c)
//
//   view_from_object = view_from_world ∘ world_from_object ∘ object_from_template.
// Composing once per object and frame leaves one matrix-vector product per vertex.

#include <ndrender/scene/scene.h>

#include <Eigen/Dense>

namespace ndr {

struct AffineMap {
  Eigen::MatrixXd linear;  // n×n
  Eigen::VectorXd offset;  // n

  Eigen::VectorXd operator()(const Eigen::Ref<const Eigen::VectorXd>& p) const {
    return linear * p + offset;
  }
};

// kWorld: the same maps without the camera (world_from_object), for exports of the posed geometry.
enum class CoordinateFrame { kView, kWorld };

AffineMap view_from_object(const Scene& scene, const SceneObject& object, double t,
                           CoordinateFrame frame = CoordinateFrame::kView);
// The camera's pose at t: its keys, after a Schlegel view's base frame when it has one.
Pose world_from_camera(const Scene& scene, double t);
// view_from_object without a Gaussian's template map: the camera after the object's pose.
AffineMap view_from_pose(const Scene& scene, const SceneObject& object, double t,
                         CoordinateFrame frame = CoordinateFrame::kView);

}  // namespace ndr
