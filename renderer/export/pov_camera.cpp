#include <ndrender/export/pov_camera.h>

namespace ndr {

PovCamera match_pov_camera(const PovLastStep& step, const PovImageFraming& framing,
                           double z_behind) {
  const double w = framing.width, h = framing.height, s = framing.scale, f = step.focal_length;
  PovCamera cam;
  if (step.perspective) {
    cam.orthographic = false;
    cam.location = {0, 0, -step.eye_distance};
    cam.direction = {framing.centre.x(), framing.centre.y(), f};
    cam.right = {w / s, 0, 0};
    cam.up = {0, h / s, 0};
  } else {
    cam.orthographic = true;
    cam.location = {framing.centre.x() / f, framing.centre.y() / f, z_behind};
    cam.direction = {0, 0, 1};
    cam.right = {w / (s * f), 0, 0};
    cam.up = {0, h / (s * f), 0};
  }
  return cam;
}

double pixels_to_world(const PovLastStep& step, const PovImageFraming& framing,
                       const Eigen::Vector3d& p, double pixels) {
  const double per_unit = framing.scale * step.focal_length;  // pixels per world unit at w = 1
  if (!step.perspective) return pixels / per_unit;
  return pixels * (p.z() + step.eye_distance) / per_unit;
}

Eigen::Vector2d pov_pixel_of(const PovLastStep& step, const PovImageFraming& framing,
                             const Eigen::Vector3d& p) {
  const double k =
      step.perspective ? step.focal_length / (p.z() + step.eye_distance) : step.focal_length;
  const Eigen::Vector2d image(k * p.x(), k * p.y());
  return {0.5 * framing.width + framing.scale * (image.x() - framing.centre.x()),
          0.5 * framing.height - framing.scale * (image.y() - framing.centre.y())};
}

}  // namespace ndr
