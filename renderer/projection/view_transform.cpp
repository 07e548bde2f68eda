#include <ndrender/projection/view_transform.h>

namespace ndr {

AffineMap view_from_object(const Scene& scene, const SceneObject& object, double t) {
  const int n = scene.dim;
  AffineMap map{Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Zero(n)};
  if (object.gaussian) {
    // The template is the unit sphere's wire frame; the Gaussian stretches it along its axes by
    // s·√λ (eq. 17) and turns it with E(t) (eq. 18) about the mean μ(t) (eq. 16).
    const GaussianFrame g = object.gaussian->frame_at(t);
    map.linear = g.axes * (object.gaussian_scale * g.axis_lengths).asDiagonal();
    map.offset = g.mean;
  }
  const Pose world_from_object = object.motion.at(t, n);
  const Pose world_from_camera = scene.camera.motion.at(t, n);
  const Eigen::MatrixXd view_from_world = world_from_camera.rotation.transpose();
  map.linear = view_from_world * world_from_object.rotation * map.linear;
  map.offset = view_from_world * (world_from_object.rotation * map.offset +
                                  world_from_object.translation - world_from_camera.translation);
  return map;
}

}  // namespace ndr
