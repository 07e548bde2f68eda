#pragma once
// ScenePose: what the motion of a built scene does at a frame, the one definition for Python
// (Scene.pose, Scene.projection_frame), `ndrender check` and the viewers.
//  - pose: the object's placement in the world, world = R·p + t (its PosePath at the frame).
//  - projection frame: the n × d frame F whose columns are the first d rows of the view rotation
//    R_cᵀ·R (R_c the camera's), so that an orthographic picture of an object point p is Fᵀp up to
//    the translation and the image scale; d = 2 with an orthographic camera, else 3 (the 3-D view
//    before the last perspective step). For a tour seen by an unmoved camera, F is the tour's
//    frame.

#include <ndrender/math/pose.h>
#include <ndrender/scene/scene.h>

namespace ndr {

// The object's pose at `frame` (any real frame; outside the keys the pose holds).
Pose object_pose(const Scene& scene, std::size_t object, double frame);
// d for the scene's camera: 2 orthographic, 3 perspective.
int projection_frame_dim(const Scene& scene);
// The object's projection frame at `frame` (n × d).
Eigen::MatrixXd object_projection_frame(const Scene& scene, std::size_t object, double frame);
Eigen::MatrixXd object_projection_frame(const Scene& scene, const SceneObject& object,
                                        double frame);

}  // namespace ndr
