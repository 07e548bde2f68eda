// Hidden lines (raster/hidden_lines.h) against answers worked out by hand: a turned 3-cube with
// opaque faces shows three faces, and the three edges at the vertex behind them are hidden; the
// others are not. "hide" leaves the hidden parts out, and vertex dots behind faces go with them.
#include <gtest/gtest.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/raster/draw_list.h>

#include <cmath>
#include <map>
#include <set>

#include "render/test_scenes.h"

namespace ndr {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;

// The 3-cube of circumradius 1 (vertex v has coordinate k positive when bit k is set), turned
// 30° in the plane (x, z) and then 25° in the plane (y, z), each moving +x (then +y) towards +z,
// away from the eye at z = −3: the faces x = −a, y = −a and z = −a face the eye and the other
// three face away. An edge is hidden when both its faces face away: the three edges of vertex 7
// = (+, +, +), the one vertex on no front face, which the front faces cover in the picture.
Scene turned_cube(HiddenLines mode) {
  Scene scene = test::empty_scene(3, 320, 240);
  SceneObject cube;
  cube.name = "cube";
  cube.mesh = make_hypercube(3);
  build_polytope_faces(cube.mesh, FacedShape::kHypercube, false);
  const Eigen::MatrixXd turn =
      test::plane_rotation(3, 1, 2, 25 * kDegree) * test::plane_rotation(3, 0, 2, 30 * kDegree);
  cube.motion = PosePath({{0.0, {turn, Eigen::VectorXd::Zero(3)}}});
  cube.style.face_opacity = 1;
  cube.style.depth_cue = DepthCue::kNone;
  cube.style.vertex_radius_px = 2;
  cube.style.hidden = mode;
  scene.objects.push_back(std::move(cube));
  return scene;
}

// Per edge: the fraction of its drawn length that is hidden, and whether any of it is drawn.
struct EdgeShare {
  double hidden = 0, total = 0;
};
std::map<std::uint32_t, EdgeShare> edge_shares(const DrawList& list) {
  std::map<std::uint32_t, EdgeShare> shares;
  for (const EdgePiece& p : list.pieces) {
    EdgeShare& s = shares[p.item];
    s.total += piece_length(p);
    if (p.hidden) s.hidden += piece_length(p);
  }
  return shares;
}

TEST(HiddenLines, TurnedCubeHidesTheThreeEdgesBehindItsFrontFaces) {
  const Scene scene = turned_cube(HiddenLines::kDashed);
  const DrawItems items(scene, {}, false);
  DrawList list;
  items.build(0, list, DrawItems::DrawOrder::kDepth, 1, DrawItems::Dashes::kPatterns);
  // The answer by hand: the edges of vertex 7, by their ends.
  const std::set<std::pair<std::uint32_t, std::uint32_t>> hidden_by_hand = {{3, 7}, {5, 7}, {6, 7}};
  const WireMesh& mesh = scene.objects[0].mesh;
  const auto shares = edge_shares(list);
  ASSERT_EQ(shares.size(), 12u);  // every edge is drawn in pieces, and some of each is drawn
  std::set<std::pair<std::uint32_t, std::uint32_t>> hidden;
  for (std::uint32_t e = 0; e < mesh.edges.size(); ++e) {
    const std::pair ends{mesh.edges[e][0], mesh.edges[e][1]};
    const EdgeShare& s = shares.at(e);
    SCOPED_TRACE("edge " + std::to_string(ends.first) + "–" + std::to_string(ends.second));
    // Hidden: all but where it runs within kInset of a front face's side (its end at the outline,
    // and where it crosses a front edge): about a pixel of its length. Visible: all but at most
    // a pixel, where its end at the outline meets a back face, whose depth plane (the
    // rasteriser's least-squares fit, exact only at an orthographic view) misses the corner's
    // depth by about the depth bias.
    if (s.hidden > 0.5 * s.total) {
      EXPECT_LT(s.total - s.hidden, 1.5);
      hidden.insert(ends);
    } else {
      EXPECT_LT(s.hidden, 1.0);
    }
  }
  EXPECT_EQ(hidden, hidden_by_hand);
  // The dot of vertex 7 is hidden too; the other seven are drawn.
  std::size_t dots = 0;
  for (std::size_t pos = 0; pos < list.size(); ++pos)
    if (list.item(pos) >= mesh.edges.size() && list.item(pos) < items.item_count()) ++dots;
  EXPECT_EQ(dots, 7u);
}

TEST(HiddenLines, HideLeavesTheHiddenPartsOut) {
  const Scene scene = turned_cube(HiddenLines::kHide);
  const DrawItems items(scene, {}, false);
  DrawList list;
  items.build(0, list);
  for (const EdgePiece& p : list.pieces) EXPECT_FALSE(p.hidden);
  const auto shares = edge_shares(list);
  // Nine edges drawn whole; the three at vertex 7 at most as stubs at the outline.
  std::size_t whole = 0;
  for (const auto& [e, s] : shares) whole += s.total > 5 ? 1 : 0;
  EXPECT_EQ(whole, 9u);
}

TEST(HiddenLines, ShowDrawsEveryEdgeWhole) {
  const Scene scene = turned_cube(HiddenLines::kShow);
  const DrawItems items(scene, {}, false);
  DrawList list;
  items.build(0, list);
  EXPECT_TRUE(list.pieces.empty());
  EXPECT_EQ(list.size(), 12u + 8u);
}

// One face in front of a longer segment: exactly the part behind the face (by more than the
// depth bias), and none where the segment runs in front of it or along its side.
TEST(HiddenLines, IntervalsAreThePartsBehindTheFace) {
  std::vector<PixelPoint> square{{10, 10, 5}, {30, 10, 5}, {30, 30, 5}, {10, 30, 5}};
  Framing framing;
  std::vector<FaceSide> sides;
  const auto face = prepare_face(square, 100, 100, framing, {}, {}, sides);
  ASSERT_TRUE(face);
  FaceOcclusion occlusion;
  occlusion.build({&*face, 1}, sides, 100, 100, 0.5);
  std::vector<std::pair<double, double>> hidden;
  // Behind (depth 8 > 5 + 0.5), from x = 0 to 40 at y = 20: hidden from x = 10.25 to 29.75.
  occlusion.hidden_intervals({0, 20, 8}, {40, 20, 8}, hidden);
  ASSERT_EQ(hidden.size(), 1u);
  EXPECT_NEAR(hidden[0].first, 10.25 / 40, 1e-6);  // float sides: 10⁻⁶ of the segment
  EXPECT_NEAR(hidden[0].second, 29.75 / 40, 1e-6);
  // In front, or within the bias: nothing.
  occlusion.hidden_intervals({0, 20, 4}, {40, 20, 4}, hidden);
  EXPECT_TRUE(hidden.empty());
  occlusion.hidden_intervals({0, 20, 5.4}, {40, 20, 5.4}, hidden);
  EXPECT_TRUE(hidden.empty());
  // Piercing the face: depth 4 at x = 0 to 8 at x = 40 crosses 5.5 at x = 15.
  occlusion.hidden_intervals({0, 20, 4}, {40, 20, 8}, hidden);
  ASSERT_EQ(hidden.size(), 1u);
  EXPECT_NEAR(hidden[0].first, 15.0 / 40, 1e-6);
  // Along the face's side (its own edge): never hidden.
  occlusion.hidden_intervals({10, 10, 9}, {30, 10, 9}, hidden);
  EXPECT_TRUE(hidden.empty());
  EXPECT_TRUE(occlusion.hides({20, 20, 9}));
  EXPECT_FALSE(occlusion.hides({20, 20, 5}));
  EXPECT_FALSE(occlusion.hides({50, 20, 9}));
}

}  // namespace
}  // namespace ndr
