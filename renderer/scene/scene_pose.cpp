#include <ndrender/core/error.h>
#include <ndrender/scene/scene_pose.h>

namespace ndr {

Pose object_pose(const Scene& scene, std::size_t object, double frame) {
  NDR_DCHECK(object < scene.objects.size());
  return scene.objects[object].motion.at(frame, scene.dim);
}

int projection_frame_dim(const Scene& scene) {
  return scene.camera.kind == ProjectionKind::kOrthographic ? 2 : 3;
}

Eigen::MatrixXd object_projection_frame(const Scene& scene, std::size_t object, double frame) {
  NDR_DCHECK(object < scene.objects.size());
  return object_projection_frame(scene, scene.objects[object], frame);
}

Eigen::MatrixXd object_projection_frame(const Scene& scene, const SceneObject& object,
                                        double frame) {
  const Eigen::MatrixXd view = scene.camera.motion.at(frame, scene.dim).rotation.transpose() *
                               object.motion.at(frame, scene.dim).rotation;
  return view.topRows(projection_frame_dim(scene)).transpose();
}

}  // namespace ndr
