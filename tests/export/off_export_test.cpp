// Tests of `export off` (export/off_export.h): a frame's posed and sliced geometry, written as
// n-D OFF, reads back through the OFF reader with the same counts and coordinates.
#include <gtest/gtest.h>
#include <ndrender/export/off_export.h>
#include <ndrender/geometry/off_reader.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <filesystem>
#include <fstream>

namespace ndr {
namespace {
namespace fs = std::filesystem;

Scene scene_from(const std::string& objects) {
  return build_scene(
      parse_scene(R"({"dim": 4, "animation": {"frames": 3}, "objects": [)" + objects + "]}",
                  "off_export_test.json"));
}

fs::path out_file(const std::string& name) {
  const fs::path d = fs::path(NDRENDER_BINARY_DIR) / "tests" / "export" / "out" / "off_unit";
  fs::create_directories(d);
  return d / name;
}

// Coordinates are written to full double precision; the cut's arithmetic is exact to rounding.
constexpr double kTolerance = 1e-12;

TEST(OffExport, TheFourCubesSectionAtWZeroReadsBackAsACube) {
  const Scene scene = scene_from(R"({"shape": "hypercube", "slice": {"normal": [0, 0, 0, 1]}})");
  const fs::path file = out_file("cube_section.off");
  export_off(scene, 0, 0, file);
  const OffPolytope back = read_off(file);
  EXPECT_EQ(back.mesh.vertices.rows(), 4);
  EXPECT_EQ(back.mesh.vertices.cols(), 8);
  EXPECT_EQ(back.mesh.edges.size(), 12u);
  EXPECT_EQ(back.mesh.faces.size(), 6u);
  for (Eigen::Index v = 0; v < back.mesh.vertices.cols(); ++v) {
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(std::abs(back.mesh.vertices(k, v)), 0.5, kTolerance) << "vertex " << v;
    EXPECT_NEAR(back.mesh.vertices(3, v), 0.0, kTolerance) << "vertex " << v;
  }
}

TEST(OffExport, AMovingCutWritesEachFramesSectionInTheWorld) {
  // The cut moves from w = −0.25 to 0.25 while the object stands at x = 2: every written vertex
  // lies on the frame's hyperplane and inside the translated cube.
  const Scene scene = scene_from(R"({"shape": "hypercube", "keys": [{"frame": 0,
      "translation": [2, 0, 0, 0]}], "slice": {"keys": [{"frame": 0, "offset": -0.25},
      {"frame": 2, "offset": 0.25}]}})");
  for (int frame = 0; frame < 3; ++frame) {
    const WireMesh written = posed_geometry(scene, 0, frame);
    const fs::path file = out_file("moving_" + std::to_string(frame) + ".off");
    export_off(scene, 0, frame, file);
    const OffPolytope back = read_off(file);
    ASSERT_EQ(back.mesh.vertices.cols(), written.vertices.cols());
    EXPECT_EQ(back.mesh.edges.size(), written.edges.size());
    EXPECT_EQ(back.mesh.faces.size(), written.faces.size());
    EXPECT_EQ(back.mesh.vertices.cols(), 8);
    const double w = -0.25 + 0.25 * frame;
    for (Eigen::Index v = 0; v < back.mesh.vertices.cols(); ++v) {
      EXPECT_NEAR(back.mesh.vertices(3, v), w, kTolerance) << "frame " << frame;
      EXPECT_NEAR(std::abs(back.mesh.vertices(0, v) - 2), 0.5, kTolerance) << "frame " << frame;
    }
  }
}

TEST(OffExport, AnObjectWithoutASliceWritesItsWholeMeshWithCells) {
  const Scene scene = scene_from(R"({"shape": "24-cell"})");
  const fs::path file = out_file("cell24.off");
  export_off(scene, 0, 0, file);
  const OffPolytope back = read_off(file);
  EXPECT_EQ(back.mesh.vertices.cols(), 24);
  EXPECT_EQ(back.mesh.edges.size(), 96u);
  EXPECT_EQ(back.mesh.faces.size(), 96u);
  EXPECT_EQ(back.mesh.cells.size(), 24u);
}

TEST(OffExport, ASliceTourWritesThePointsOfItsSlabNotTheFaintOnes) {
  // 400 points of a tilted grid: the slab of half-width 0.35 about the tour's plane at frame 0
  // (the grand tour's first target) keeps those within 0.35 of it; the faint others are left out.
  const fs::path csv = out_file("slice_tour_points.csv");
  {
    std::ofstream out(csv);
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j)
        out << 0.1 * i - 1 << ",0," << 0.1 * j - 1 << "," << 0.05 * (i - j) << "\n";
  }
  const Scene scene = build_scene(parse_scene(
      R"({"dim": 4, "camera": {"projection": "orthographic"}, "objects": [{"shape": {"type":
          "points", "file": ")" +
          csv.string() + R"("}, "tour": {"type": "grand", "targets": 2, "seed": 3, "slice":
          {"half_width": 0.35, "outside_opacity": 0.3, "anchor": [0, 0, 0, 0]}}}]})",
      "off_export_test.json"));
  const Eigen::MatrixXd& p = scene.objects[0].mesh.vertices;
  const Eigen::MatrixXd r = scene.objects[0].motion.at(0).rotation;
  const Eigen::MatrixXd f = r.topRows(2).transpose();
  Eigen::Index inside = 0;
  for (Eigen::Index v = 0; v < p.cols(); ++v)
    inside += (p.col(v) - f * (f.transpose() * p.col(v))).norm() <= 0.35 ? 1 : 0;
  const WireMesh written = posed_geometry(scene, 0, 0);
  EXPECT_EQ(written.vertices.cols(), inside);
  EXPECT_GT(inside, 0);
  EXPECT_LT(inside, p.cols());
  // In the world: each written point is the pose applied to one in the slab.
  for (Eigen::Index v = 0; v < written.vertices.cols(); ++v) {
    const Eigen::VectorXd object = r.transpose() * written.vertices.col(v);
    EXPECT_LE((object - f * (f.transpose() * object)).norm(), 0.35 + kTolerance) << v;
  }
}

}  // namespace
}  // namespace ndr
