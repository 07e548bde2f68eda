#include <ndrender/projection/view_transform.h>

namespace ndr {
namespace {

// camera⁻¹ ∘ world_from_object(t) ∘ (the Gaussian's template map, with `gaussian`).
AffineMap object_map(const Scene& scene, const SceneObject& object, double t, const Pose& camera,
                     bool gaussian) {
  const int n = scene.dim;
  AffineMap map{Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Zero(n)};
  if (gaussian && object.gaussian) {
    // The template is the unit sphere's wire frame; the Gaussian stretches it along its axes by
    // s·√λ (eq. 17) and turns it with E(t) (eq. 18) about the mean μ(t) (eq. 16).
    const GaussianFrame g = object.gaussian->frame_at(t);
    map.linear = g.axes * (object.gaussian_scale * g.axis_lengths).asDiagonal();
    map.offset = g.mean;
  }
  const Pose world_from_object = object.motion.at(t, n);
  const Eigen::MatrixXd view_from_world = camera.rotation.transpose();
  map.linear = view_from_world * world_from_object.rotation * map.linear;
  map.offset = view_from_world * (world_from_object.rotation * map.offset +
                                  world_from_object.translation - camera.translation);
  return map;
}

}  // namespace

Pose world_from_camera(const Scene& scene, double t) {
  Pose camera = scene.camera.motion.at(t, scene.dim);
  if (scene.camera.schlegel) {  // the keys turn in the Schlegel frame: (S·R_k, o + S·t_k)
    const Pose& base = scene.camera.schlegel->base;
    camera.translation = base.translation + base.rotation * camera.translation;
    camera.rotation = base.rotation * camera.rotation;
  }
  return camera;
}

AffineMap view_from_object(const Scene& scene, const SceneObject& object, double t,
                           CoordinateFrame frame) {
  const Pose camera =
      frame == CoordinateFrame::kView ? world_from_camera(scene, t) : Pose::identity(scene.dim);
  return object_map(scene, object, t, camera, true);
}

AffineMap view_from_pose(const Scene& scene, const SceneObject& object, double t,
                         CoordinateFrame frame) {
  const Pose camera =
      frame == CoordinateFrame::kView ? world_from_camera(scene, t) : Pose::identity(scene.dim);
  return object_map(scene, object, t, camera, false);
}

}  // namespace ndr
