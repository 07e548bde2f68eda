// Back-facing facets (raster/facet_culling.h), counted by hand: a 4-cube (vertices (±½)⁴) with
// the eye on an axis faces it with one cell, w = −½, and draws that cube's 6 squares, 12 edges
// and 8 vertices; posed so that the eye lies along the diagonal (d, d, d, d) of its own frame it
// faces it with the 4 cells x_k = +½, which share 6 squares (one per pair), so 24 − 6 = 18
// squares, and every edge and vertex but those with all other coordinates −½: 32 − 4 = 28 edges
// and 16 − 1 = 15 vertices. A 3-cube shows 3 of its 6 faces when turned to show a corner.
#include <gtest/gtest.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/raster/draw_list.h>

#include "render/test_scenes.h"

namespace ndr {
namespace {

struct Counts {
  std::size_t facets = 0, faces = 0, edges = 0, vertices = 0;
  friend bool operator==(const Counts&, const Counts&) = default;
};
std::ostream& operator<<(std::ostream& out, const Counts& c) {
  return out << c.facets << " facets, " << c.faces << " faces, " << c.edges << " edges, "
             << c.vertices << " vertices";
}

Counts counts(const FacetCulling& culling, const WireMesh& mesh) {
  Counts c;
  c.facets = culling.drawn_facets();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) c.faces += culling.face_drawn(f);
  for (std::size_t e = 0; e < mesh.edges.size(); ++e) c.edges += culling.edge_drawn(e);
  for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
    c.vertices += culling.vertex_drawn(static_cast<std::size_t>(v));
  return c;
}

WireMesh cube(int n) {
  WireMesh mesh = make_hypercube(n);
  build_polytope_faces(mesh, FacedShape::kHypercube, n == 4);
  return mesh;
}

// A rotation R whose last row is −u, u = (1, 1, 1, 1)/2: the eye of the first step, at −d·ê₄ in
// view space, is then at Rᵀ·(−d·ê₄) = d·u in the cube's frame, on its diagonal. A Householder
// reflection that maps ê₄ to −u is symmetric, so its last row is −u; negating its first row makes
// it a rotation and keeps the last row.
Eigen::MatrixXd diagonal_to_eye() {
  const Eigen::Vector4d u = Eigen::Vector4d::Constant(0.5);
  const Eigen::Vector4d w = (Eigen::Vector4d::UnitW() + u).normalized();
  Eigen::MatrixXd r = Eigen::Matrix4d::Identity() - 2 * w * w.transpose();
  r.row(0) *= -1;
  return r;
}

AffineMap pose(const Eigen::MatrixXd& rotation) {
  return {rotation, Eigen::VectorXd::Zero(rotation.rows())};
}

TEST(FacetCulling, FourCubeWithTheEyeOnAnAxisDrawsOneCell) {
  const WireMesh mesh = cube(4);
  ASSERT_EQ(mesh.cells.size(), 8u);
  Camera camera;
  camera.steps.assign(2, ProjectionStep{1.0, 3.0});
  const ProjectionChain chain(camera, 4);
  FacetCulling culling(mesh, 4);
  culling.update(pose(Eigen::MatrixXd::Identity(4, 4)), chain);
  EXPECT_EQ(counts(culling, mesh), (Counts{1, 6, 12, 8}));
  // The drawn cell is w = −½: its vertices have bit 3 clear.
  for (Eigen::Index v = 0; v < 16; ++v)
    EXPECT_EQ(culling.vertex_drawn(static_cast<std::size_t>(v)), (v & 8) == 0) << v;
  // Orthographic: the eye at infinity on the same axis.
  camera.kind = ProjectionKind::kOrthographic;
  culling.update(pose(Eigen::MatrixXd::Identity(4, 4)), ProjectionChain(camera, 4));
  EXPECT_EQ(counts(culling, mesh), (Counts{1, 6, 12, 8}));
}

TEST(FacetCulling, FourCubeWithTheEyeOnADiagonalDrawsFourCells) {
  const WireMesh mesh = cube(4);
  const Eigen::MatrixXd r = diagonal_to_eye();
  ASSERT_NEAR(r.determinant(), 1.0, 1e-12);
  // The eye of step 1 is at −d·ê₄ in view space, at Rᵀ·(−d·ê₄) = d·(1, 1, 1, 1)/2 in the cube's.
  const Eigen::Vector4d eye_in_object = r.transpose() * Eigen::Vector4d(0, 0, 0, -3.0);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(eye_in_object[k], 1.5, 1e-12);
  for (const double d : {3.0, 1.2}) {  // the eye at (1.5, …) and at (0.6, …): both outside
    Camera camera;
    camera.steps.assign(2, ProjectionStep{1.0, d});
    FacetCulling culling(mesh, 4);
    culling.update(pose(r), ProjectionChain(camera, 4));
    EXPECT_EQ(counts(culling, mesh), (Counts{4, 18, 28, 15})) << "eye distance " << d;
    // Vertex 0, (−½)⁴, lies on no drawn cell.
    EXPECT_FALSE(culling.vertex_drawn(0));
  }
}

TEST(FacetCulling, TurnedThreeCubeDrawsThreeFaces) {
  const WireMesh mesh = cube(3);
  Camera camera;
  camera.steps.assign(1, ProjectionStep{1.0, 3.0});
  FacetCulling culling(mesh, 3);
  culling.update(pose(test::plane_rotation(3, 1, 2, 0.44) * test::plane_rotation(3, 0, 2, 0.52)),
                 ProjectionChain(camera, 3));
  // The faces x = −a, y = −a and z = −a: 3 faces, 9 edges, 7 vertices (all but (+, +, +)).
  EXPECT_EQ(counts(culling, mesh), (Counts{3, 3, 9, 7}));
  EXPECT_FALSE(culling.vertex_drawn(7));
}

// Through the draw list: the culled cells' faces, edges and dots are not in the frame.
TEST(FacetCulling, DrawListLeavesCulledElementsOut) {
  Scene scene = test::empty_scene(4, 320, 240);
  SceneObject o;
  o.name = "cube";
  o.mesh = cube(4);
  // Turned in 3-D too (which keeps the eye on the diagonal), so that no square is seen edge-on.
  const Eigen::MatrixXd turn =
      test::plane_rotation(4, 0, 2, 0.3) * test::plane_rotation(4, 1, 2, 0.2) * diagonal_to_eye();
  o.motion = PosePath({{0.0, {turn, Eigen::VectorXd::Zero(4)}}});
  o.style.face_opacity = 0.3f;
  o.style.vertex_radius_px = 2;
  o.style.cull = Culling::kBack;
  scene.objects.push_back(std::move(o));
  const DrawItems items(scene, {}, false);
  DrawList list;
  items.build(0, list);
  EXPECT_EQ(list.faces.size(), 18u);
  EXPECT_EQ(list.size(), 28u + 15u);
  scene.objects[0].style.cull = Culling::kNone;
  const DrawItems all(scene, {}, false);
  all.build(0, list);
  EXPECT_EQ(list.faces.size(), 24u);
  EXPECT_EQ(list.size(), 32u + 16u);
}

}  // namespace
}  // namespace ndr
