// Tests of what the glTF export adds for viewers (gltf_exporter.h): the camera node puts every
// vertex where ndrender's picture has it, tubes and ribbons sit on their edges with the stroke's
// width, and faces are triangles over the style's points with the face colour and opacity.
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/export/gltf_exporter.h>
#include <ndrender/export/view_3d.h>
#include <ndrender/scene/scene_loader.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace ndr {
namespace {
namespace fs = std::filesystem;

Scene scene_from(const std::string& name, const std::string& json) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "tests" / "export" / "out" / "gltf_unit";
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".json");
  std::ofstream(p) << json;
  return load_scene(p);
}

// A rotating 4-cube; `camera` is the scene's camera object, `shift` a translation of the cube.
Scene cube(const std::string& name, const std::string& camera,
           const std::string& shift = "[0, 0, 0, 0]") {
  const std::string keys =
      R"([{"frame": 0, "rotations": [[0, 3, 20], [1, 2, 10]], "translation": )" + shift +
      R"(}, {"frame": 8, "rotations": [[0, 3, 80], [1, 2, 50]], "translation": )" + shift + "}]";
  return scene_from(name, R"({"dim": 4, "animation": {"frames": 9, "fps": 8},
    "image": {"width": 200, "height": 150}, "camera": )" +
                              camera + R"(,
    "objects": [{"name": "cube", "shape": "hypercube",
      "style": {"edge_width": 4, "vertex_radius": 0}, "keys": )" +
                              keys + "}]}");
}

// The pixel at which the glTF camera shows glTF point g (three.js's projection: view matrix from
// the node's rotation and translation, then the camera's projection matrix).
Eigen::Vector2d gltf_pixel(const GltfCamera& c, const Eigen::Vector3d& g, int width, int height) {
  const Eigen::Quaterniond q(c.rotation[3], c.rotation[0], c.rotation[1], c.rotation[2]);
  const Eigen::Vector3d v = q.conjugate() * (g - c.position);  // camera space, looking along −z
  Eigen::Vector2d ndc;
  if (c.perspective) {
    const double fy = 1 / std::tan(0.5 * c.yfov);
    ndc = {fy / c.aspect * v.x() / -v.z(), fy * v.y() / -v.z()};
  } else {
    ndc = {v.x() / c.xmag, v.y() / c.ymag};
  }
  return {0.5 * (ndc.x() + 1) * width, 0.5 * (1 - ndc.y()) * height};
}

// The largest distance, in pixels, between where ndrender and the glTF camera put the vertices.
double worst_camera_error(const Scene& scene) {
  const View3d view(scene);
  const LineAnimation a = build_line_animation(view, {});
  EXPECT_TRUE(a.camera.has_value());
  double worst = 0;
  std::vector<std::optional<View3dPoint>> pts;
  for (std::size_t k = 0; k < a.key_frames.size(); ++k) {
    view.vertices(0, a.key_frames[k], pts);
    for (const auto& q : pts) {
      const Eigen::Vector2d want = pov_pixel_of(view.last_step(), view.image_framing(), q->p);
      const Eigen::Vector2d got = gltf_pixel(*a.camera, gltf_from_view3(q->p).cast<double>(),
                                             scene.image.width, scene.image.height);
      worst = std::max(worst, (got - want).norm());
    }
  }
  return worst;
}

TEST(GltfCamera, CentredFramingIsNdrendersPictureExactly) {
  // An explicit scale centres the picture on the eye's axis: glTF's symmetric frustum is exact.
  // 1e-3 px: float32 positions of a 200-px picture (~1e-5 px) with room to spare.
  EXPECT_LT(worst_camera_error(cube("camera_centred", R"({"eye_distance": 3, "scale": 150})")),
            1e-3);
}

TEST(GltfCamera, FittedFramingIsWithinAPixel) {
  // A fitted framing of a cube moved off the eye's axis is off-centre; the camera turns toward its
  // centre (gltf_exporter.h), which tilts the picture plane.
  const Scene s = cube("camera_fit", R"({"eye_distance": 3})", "[0.4, -0.3, 0, 0]");
  const double worst = worst_camera_error(s);
  std::printf("[gltf camera] fitted framing (centre %.4f, %.4f): worst error %.3f px\n",
              View3d(s).framing().centre.x(), View3d(s).framing().centre.y(), worst);
  EXPECT_LT(worst, 1.0);
}

TEST(GltfCamera, OrthographicIsExact) {
  EXPECT_LT(worst_camera_error(
                cube("camera_ortho", R"({"projection": "orthographic", "eye_distance": 3})")),
            1e-3);
}

TEST(GltfEdges, TubesAndRibbonsSitOnTheirEdgesWithTheStrokeWidth) {
  const Scene s = cube("tubes", R"({"eye_distance": 3, "scale": 150})");
  const View3d view(s);
  for (GltfEdges kind : {GltfEdges::kTubes, GltfEdges::kRibbons}) {
    GltfExportOptions o;
    o.edges = kind;
    const LineAnimation a = build_line_animation(view, o);
    const LineMesh& m = a.meshes[0];
    ASSERT_EQ(m.primitives[0].mode, LineMode::kTriangles);
    const int ring = kind == GltfEdges::kTubes ? kGltfTubeSides : 2;
    const std::size_t edges = s.objects[0].mesh.edges.size();
    const auto& stream = m.positions[m.primitives[0].positions];
    ASSERT_EQ(stream.keys[0].cols(), static_cast<Eigen::Index>(2 * ring * edges));
    EXPECT_EQ(m.primitives[0].indices.size(), edges * (kind == GltfEdges::kTubes ? 6 * ring : 6));
    std::vector<std::optional<View3dPoint>> pts;
    for (std::size_t k : {std::size_t{0}, a.key_frames.size() - 1}) {
      view.vertices(0, a.key_frames[k], pts);
      for (std::size_t e = 0; e < edges; ++e) {
        for (int end = 0; end < 2; ++end) {
          const View3dPoint& q = *pts[s.objects[0].mesh.edges[e][end]];
          const auto first = static_cast<Eigen::Index>((2 * e + end) * ring);
          const Eigen::Matrix3Xf ringk = stream.keys[k].middleCols(first, ring);
          // Centre: the end of the edge (the ring's offsets cancel); float32 coordinates.
          const Eigen::Vector3f centre = ringk.rowwise().mean();
          EXPECT_LT((centre - gltf_from_view3(q.p)).norm(), 1e-5f);
          // Radius in pixels: ρ = r·w/(s·f) for r = half the edge width (2 px); every ring
          // vertex is ρ from the end (across the edge: ⟂ to it by construction).
          const double rho = 2.0 * (q.p.z() + view.last_step().eye_distance) /
                             (view.framing().scale * view.last_step().focal_length);
          for (int j = 0; j < ring; ++j)
            EXPECT_NEAR((ringk.col(j) - centre).norm(), rho, 1e-5 * (1 + rho));
        }
      }
    }
  }
}

TEST(GltfFaces, FacesAreBlendedTrianglesWithTheFaceColour) {
  Scene s = cube("faces", R"({"eye_distance": 3, "scale": 150})");
  SceneObject& o = s.objects[0];
  o.style.face_opacity = 0.3f;
  o.style.face_color = {0.2f, 0.4f, 0.8f};
  o.style.depth_cue = DepthCue::kNone;
  // Two squares of the 4-cube (vertex v has coordinate k positive when bit k is set): the square
  // of axes 0, 1 at x₂ = x₃ = −, and the square of axes 2, 3 at x₀ = x₁ = +.
  o.mesh.faces.push_back(std::vector<std::uint32_t>{0, 1, 3, 2});
  o.mesh.faces.push_back(std::vector<std::uint32_t>{3, 7, 15, 11});
  const View3d view(s);
  GltfExportOptions options;
  options.faces = true;
  const LineAnimation a = build_line_animation(view, options);
  const LineMesh& m = a.meshes[0];
  const LinePrimitive& f = m.primitives.back();
  EXPECT_EQ(f.name, "faces");
  EXPECT_EQ(f.mode, LineMode::kTriangles);
  EXPECT_EQ(f.indices, (std::vector<std::uint32_t>{0, 1, 3, 0, 3, 2, 3, 7, 15, 3, 15, 11}));
  // Positions: the mesh's vertices at every key; colour: face colour, alpha = opacity.
  EXPECT_EQ(m.positions[f.positions].keys.size(), a.key_frames.size());
  EXPECT_TRUE(m.positions[f.positions].keys.back().isApprox(m.positions[0].keys.back()));
  const Eigen::Vector4f c = m.colors[f.colors].keys[0].col(5);
  EXPECT_NEAR(c[0], 0.2f, 1e-6);
  EXPECT_NEAR(c[2], 0.8f, 1e-6);
  EXPECT_NEAR(c[3], 0.3f, 1e-6);
  // Without --faces, or with face_opacity 0, there is no face primitive.
  EXPECT_NE(build_line_animation(view, {}).meshes[0].primitives.back().name, "faces");
}

TEST(GltfFaces, FacesOptionOnASceneWithoutFacesIsAnError) {
  const Scene s = cube("no_faces", R"({"eye_distance": 3})");
  GltfExportOptions options;
  options.faces = true;
  EXPECT_THROW(build_line_animation(View3d(s), options), InputError);
}

}  // namespace
}  // namespace ndr
