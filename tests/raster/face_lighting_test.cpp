// Lit faces (raster/face_lighting.h) against the cosine law: opaque squares over black, each
// turned its own way, come out as shade × colour, shade = k_a + (1 − k_a)·max(0, N·L), within
// 1/255 (one 8-bit step; the float pipeline is within 10⁻⁶ of it, and the tolerance is what a
// frame file can show). A face seen from behind is lit as the side the viewer sees; a face turned
// away from the light keeps the ambient part. Smooth shading interpolates its corners' shades.
#include <gtest/gtest.h>
#include <ndrender/raster/face_lighting.h>
#include <ndrender/render/frame_renderer.h>

#include <cmath>

#include "render/test_scenes.h"

namespace ndr {
namespace {

// A unit square centred at `c` with unit normal `n`, appended to `o` (vertices and one face).
void add_square(SceneObject& o, const Eigen::Vector3d& c, const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d t1 = n.cross(helper).normalized(), t2 = n.cross(t1);
  const Eigen::Index first = o.mesh.vertices.cols();
  o.mesh.vertices.conservativeResize(3, first + 4);
  const double s[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  std::vector<std::uint32_t> face;
  for (int k = 0; k < 4; ++k) {
    o.mesh.vertices.col(first + k) = c + s[k][0] * t1 + s[k][1] * t2;
    face.push_back(static_cast<std::uint32_t>(first + k));
  }
  o.mesh.faces.push_back(face);
}

struct Lit {
  Eigen::Vector3d normal;
  float shade;  // by hand
};

TEST(FaceLighting, ShadesFollowTheCosineLaw) {
  const Eigen::Vector3d light = Eigen::Vector3d(-1, 1, -2).normalized();
  const float ka = kAmbient;
  const double cos_view = 2 / std::sqrt(6.0);  // N = (0, 0, −1), facing the viewer
  const std::vector<Lit> cases = {
      {light, 1.0f},                                                 // towards the light
      {Eigen::Vector3d(0, 0, -1), float(ka + (1 - ka) * cos_view)},  // towards the viewer
      {Eigen::Vector3d(1, -1, -0.5).normalized(), ka},               // away from the light
      {-light, 1.0f},  // seen from behind: lit as the side the viewer sees, which faces the light
      {Eigen::Vector3d(-1, 0, -1).normalized(), float(ka + (1 - ka) * 3 / std::sqrt(12.0))},
  };
  Scene scene = test::empty_scene(3, 500, 120);
  scene.camera.kind = ProjectionKind::kOrthographic;
  SceneObject o;
  o.name = "squares";
  o.mesh.vertices.resize(3, 0);
  for (std::size_t i = 0; i < cases.size(); ++i)
    add_square(o, Eigen::Vector3d(2.0 * i, 0, 0), cases[i].normal);
  o.motion = PosePath({{0.0, Pose::identity(3)}});
  o.style.face_opacity = 1;
  o.style.face_color = {0.8f, 0.6f, 0.4f};
  o.style.face_shading = FaceShading::kFlat;
  o.style.edge_width_px = 0;
  o.style.vertex_radius_px = 0;
  o.style.depth_cue = DepthCue::kNone;
  scene.objects.push_back(std::move(o));
  const FrameRenderer renderer(scene);
  FrameWorkspace ws;
  Framebuffer fb;
  renderer.render(0, ws, fb, false, 1);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Eigen::Vector2d px = renderer.framing().pixel_from_image(Eigen::Vector2d(2.0 * i, 0));
    const float* p = fb.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
    SCOPED_TRACE("face " + std::to_string(i));
    EXPECT_NEAR(p[0], 0.8f * cases[i].shade, 1.0f / 255);
    EXPECT_NEAR(p[1], 0.6f * cases[i].shade, 1.0f / 255);
    EXPECT_NEAR(p[2], 0.4f * cases[i].shade, 1.0f / 255);
    EXPECT_NEAR(p[3], 1.0f, 1e-6f);
  }
  // Brighter towards the light, by the cosine law: the first three in decreasing order.
  const auto red = [&](std::size_t i) {
    const Eigen::Vector2d px = renderer.framing().pixel_from_image(Eigen::Vector2d(2.0 * i, 0));
    return fb.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()))[0];
  };
  EXPECT_GT(red(0), red(1));
  EXPECT_GT(red(1), red(2));
}

// Smooth: a vertex normal is the sum of its faces' vector areas, turned outward; a corner's shade
// is its vertex normal's (turned to the face's viewer side).
TEST(FaceLighting, SmoothCornersShadeTheirVertexNormals) {
  // A roof: two unit squares meeting at the ridge x = 0, z = −½ (towards the viewer), tilted
  // 45° each way; the ridge's vertex normal is their bisector (0, 0, −1).
  WireMesh mesh;
  mesh.vertices.resize(3, 6);
  const double h = 0.5 * std::sqrt(0.5);
  mesh.vertices << -2 * h, 0, 2 * h, -2 * h, 0, 2 * h,  // x
      -0.5, -0.5, -0.5, 0.5, 0.5, 0.5,                  // y
      0, -2 * h, 0, 0, -2 * h, 0;                       // z
  const std::uint32_t left[] = {0, 1, 4, 3}, right[] = {1, 2, 5, 4};
  mesh.faces.push_back(left);
  mesh.faces.push_back(right);
  Camera camera;
  camera.steps.assign(1, ProjectionStep{1.0, 3.0});
  const ProjectionChain chain(camera, 3);
  FaceShades shades;
  std::vector<Eigen::Vector3d> scratch;
  shade_faces(mesh, {Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()}, chain, true, shades,
              scratch);
  ASSERT_EQ(shades.corners.size(), 8u);
  const float ridge = lambert_shade(Eigen::Vector3d(0, 0, -1));
  const float left_side = lambert_shade(Eigen::Vector3d(-1, 0, -1).normalized());
  const float right_side = lambert_shade(Eigen::Vector3d(1, 0, -1).normalized());
  // Corners 1 and 4 (indices 1, 2 in the left face, 0, 3 in the right) are on the ridge.
  EXPECT_NEAR(shades.corners[1], ridge, 1e-6);
  EXPECT_NEAR(shades.corners[2], ridge, 1e-6);
  EXPECT_NEAR(shades.corners[4], ridge, 1e-6);
  EXPECT_NEAR(shades.corners[0], left_side, 1e-6);
  EXPECT_NEAR(shades.corners[6], right_side, 1e-6);
  EXPECT_GT(left_side, right_side);  // the light is on the left
  EXPECT_NEAR(shades.flat[0], (2 * left_side + 2 * ridge) / 4, 1e-6);
  // Flat: each face its own normal.
  shade_faces(mesh, {Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()}, chain, false, shades,
              scratch);
  EXPECT_NEAR(shades.flat[0], left_side, 1e-6);
  EXPECT_NEAR(shades.flat[1], right_side, 1e-6);
  EXPECT_TRUE(shades.corners.empty());
}

}  // namespace
}  // namespace ndr
