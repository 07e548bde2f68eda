#pragma once
// PovCamera: a POV-Ray camera that performs the last projection step 3 → 2 exactly as ndrender
// does, framing included, so that POV-Ray's picture of the 3-D view is ndrender's picture.
//
// ndrender's last step and framing (projection_chain.h eq. 15, framing.h):
//   x' = f·X/(Z + d),  y' = f·Y/(Z + d)                      (perspective; orthographic: x' = f·X)
//   px = W/2 + s·(x' − c_x),   py = H/2 − s·(y' − c_y)        (pixel centres at i + ½, y down)
// where (X, Y, Z) = (y_1, y_2, y_3) is the 3-D view, f and d the last step's focal length and eye
// distance, s the scale in pixels per image-plane unit and c the image-plane point at the
// picture centre.
//
// POV-Ray (left-handed, +y up, written here with the same axes: X right, Y up, Z away from the
// eye) shoots, through the pixel whose centre is (px, py), the ray
//   origin = location,  direction + u·right + v·up,   u = px/W − ½,  v = ½ − py/H.
// Perspective, with no look_at (so POV uses the vectors as given, an off-centre window):
//   location = (0, 0, −d),  direction = (c_x, c_y, f),  right = (W/s, 0, 0),  up = (0, H/s, 0).
// Proof: that ray is (c_x + (px − W/2)/s,  c_y − (py − H/2)/s,  f) ∝ (X, Y, Z + d) for every point
// on it, so f·X/(Z + d) = c_x + (px − W/2)/s, which is the framing solved for px. Same for y.
// Orthographic (x' = f·X): parallel rays along +Z from
//   location = (c_x/f, c_y/f, z_behind),  right = (W/(s·f), 0, 0),  up = (0, H/(s·f), 0).
//
// Screen-constant strokes: a sphere of radius ρ at distance w = Z + d from the eye spans
// ≈ 2ρ·s·f/w pixels, so a stroke of r pixels gets ρ = r·w/(s·f) (perspective) or r/(s·f)
// (orthographic). pixels_to_world() returns that radius.

#include <Eigen/Dense>

namespace ndr {

struct PovLastStep {
  bool perspective = true;
  double focal_length = 1;  // f of the step 3 → 2
  double eye_distance = 3;  // d of the step 3 → 2
};

struct PovImageFraming {
  int width = 0;
  int height = 0;
  double scale = 1;                                  // s, pixels per image-plane unit
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // c
};

struct PovCamera {
  bool orthographic = false;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
};

// `z_behind`: for orthographic cameras, a Z in front of which everything lies (POV-Ray sees only
// what is ahead of the location).
PovCamera match_pov_camera(const PovLastStep& step, const PovImageFraming& framing,
                           double z_behind = -1e3);

// The world radius that covers `pixels` on screen at 3-D point p (see above).
double pixels_to_world(const PovLastStep& step, const PovImageFraming& framing,
                       const Eigen::Vector3d& p, double pixels);

// Where POV-Ray's camera puts the 3-D point p, in pixels (px, py): ndrender's last step and
// framing. For tests and the clipping of strokes at the eye.
Eigen::Vector2d pov_pixel_of(const PovLastStep& step, const PovImageFraming& framing,
                             const Eigen::Vector3d& p);

}  // namespace ndr
