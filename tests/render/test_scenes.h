#pragma once
// Small scenes built directly in C++ for the render tests (no scene file involved).

#include <ndrender/geometry/hypercube.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ndr::test {

// One frame of `scene`, rendered as the CLI would (with the depth plane if asked, on `threads`
// tile threads).
inline Framebuffer render(const Scene& scene, int frame = 0, bool with_depth = false,
                          int threads = 1) {
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  Framebuffer framebuffer;
  renderer.render(frame, workspace, framebuffer, with_depth, threads);
  return framebuffer;
}

// A rotation by `angle` in the plane (i, j) of R^n.
inline Eigen::MatrixXd plane_rotation(int n, int i, int j, double angle) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n, n);
  r(i, i) = std::cos(angle);
  r(j, j) = std::cos(angle);
  r(i, j) = -std::sin(angle);
  r(j, i) = std::sin(angle);
  return r;
}

// An n-D scene with one perspective step per removed axis (f, d), no objects yet.
inline Scene empty_scene(int n, int width, int height, double f = 1.0, double d = 3.0) {
  Scene s;
  s.name = "test";
  s.dim = n;
  s.image.width = width;
  s.image.height = height;
  s.image.background = {0, 0, 0};
  s.camera.steps.assign(std::max(0, n - 2), ProjectionStep{f, d});
  return s;
}

// One object: a single vertex at `p`, drawn as a dot of `radius` px, no depth cue.
inline SceneObject point_object(const Eigen::VectorXd& p, float radius) {
  SceneObject o;
  o.name = "point";
  o.mesh.vertices = p;
  o.style.vertex_radius_px = radius;
  o.style.vertex_color = {1, 1, 1};
  o.style.depth_cue = DepthCue::kNone;
  return o;
}

// The n-cube turning by `turn` radians in the planes (0, n−1) and (1, 2) over `frames` frames.
inline SceneObject turning_hypercube(int n, int frames, double turn) {
  SceneObject o;
  o.name = "cube";
  o.mesh = make_hypercube(n);
  Eigen::MatrixXd end = plane_rotation(n, 0, n - 1, turn) * plane_rotation(n, 1, 2, 0.5 * turn);
  o.motion = PosePath({{0.0, Pose::identity(n)},
                       {double(std::max(1, frames - 1)), {end, Eigen::VectorXd::Zero(n)}}});
  o.style.edge_width_px = 1.5f;
  o.style.vertex_radius_px = 2.0f;
  return o;
}

// The largest difference of any channel of any pixel between two frames of one size.
inline float max_difference(const Framebuffer& a, const Framebuffer& b) {
  float worst = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width() * 4; ++x) {
      worst = std::max(worst, std::abs(a.row(y)[x] - b.row(y)[x]));
    }
  }
  return worst;
}

}  // namespace ndr::test
