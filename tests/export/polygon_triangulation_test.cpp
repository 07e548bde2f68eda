// Tests of the faces the exports draw: the triangulation of one n-D polygon and the style's choice
// of faces or shrunk, coloured cells (face_drawing.h).
#include <gtest/gtest.h>
#include <ndrender/export/face_drawing.h>
#include <ndrender/export/polygon_triangulation.h>

#include <cmath>

namespace ndr {
namespace {

// Corners given in 2-D, embedded in 4-D by an orthonormal pair of directions plus an offset, so
// the triangulation must find the plane itself.
Eigen::MatrixXd embed(const std::vector<Eigen::Vector2d>& p) {
  Eigen::Vector4d e1(1, 1, 0, 1), e2(0, 1, -1, -1), o(0.3, -0.2, 0.5, 2.0);
  e1.normalize();
  e2 -= e2.dot(e1) * e1;
  e2.normalize();
  Eigen::MatrixXd out(4, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = o + p[i].x() * e1 + p[i].y() * e2;
  return out;
}

double area(const std::vector<Eigen::Vector2d>& p, const Triangle& t) {
  const Eigen::Vector2d a = p[t[1]] - p[t[0]], b = p[t[2]] - p[t[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

double polygon_area(const std::vector<Eigen::Vector2d>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * s;
}

TEST(PolygonTriangulation, ConvexPolygonIsAFan) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < 5; ++i)
    p.emplace_back(std::cos(2 * M_PI * i / 5), std::sin(2 * M_PI * i / 5));
  const auto t = triangulate_polygon(embed(p));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(t[2], (Triangle{0, 3, 4}));
}

TEST(PolygonTriangulation, ConcavePolygonCoversItsAreaWithoutOverlap) {
  // An L (reflex corner at index 3) and a clockwise arrowhead (reflex corner at index 1): every
  // triangle has the polygon's orientation (none folds over) and the areas add up to the
  // polygon's. A fan from corner 0 fails both for the arrowhead: its diagonal 0–2 lies outside.
  const std::vector<std::vector<Eigen::Vector2d>> cases{
      {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},
      {{-1, 2}, {0, 1}, {1, 2}, {0, 0}},
  };
  for (const auto& p : cases) {
    const auto t = triangulate_polygon(embed(p));
    ASSERT_EQ(t.size(), p.size() - 2);
    const double total = polygon_area(p);
    double sum = 0;
    for (const Triangle& tri : t) {
      const double a = area(p, tri);
      EXPECT_GT(a * total, 0) << "a triangle against the polygon's orientation: " << tri[0] << " "
                              << tri[1] << " " << tri[2] << " of " << p.size();
      sum += a;
    }
    // Double rounding of a unit-sized polygon: 1e-12 is ~10⁴ ulps.
    EXPECT_NEAR(sum, total, 1e-12);
  }
}

TEST(PolygonTriangulation, DegeneratePolygonGetsAFan) {
  const auto t = triangulate_polygon(embed({{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(t.size(), 2u);
}

// A 3-D cube (vertex v has coordinate k positive when bit k is set) with its 6 squares.
SceneObject cube_object() {
  SceneObject o;
  o.mesh.vertices.resize(3, 8);
  for (int v = 0; v < 8; ++v)
    o.mesh.vertices.col(v) = Eigen::Vector3d(v & 1 ? 1 : -1, v & 2 ? 1 : -1, v & 4 ? 1 : -1);
  const std::vector<std::vector<std::uint32_t>> faces{{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                      {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : faces) o.mesh.faces.push_back(f);
  return o;
}

TEST(FaceDrawing, NothingUntilTheStyleGivesFacesAnOpacity) {
  SceneObject o = cube_object();
  EXPECT_TRUE(face_drawing(o).empty());
  o.style.face_opacity = 0.5f;
  const FaceDrawing d = face_drawing(o);
  EXPECT_EQ(d.points.cols(), 8);  // the mesh's own vertices
  EXPECT_TRUE(d.points.isApprox(o.mesh.vertices));
  EXPECT_EQ(d.triangles.size(), 12u);
  EXPECT_EQ(d.polygons, 6u);
  EXPECT_FLOAT_EQ(d.opacity, 0.5f);
}

TEST(FaceDrawing, PerFaceColoursGiveEachColourItsOwnCopyOfAVertex) {
  SceneObject o = cube_object();
  o.style.face_opacity = 0.5f;
  const LinearRgb red{1, 0, 0}, blue{0, 0, 1};
  o.face_colors = {red, red, red, blue, blue, blue};
  const FaceDrawing d = face_drawing(o);
  // The red faces 0–2 and the blue faces 3–5 each touch all 8 vertices: 16 points.
  ASSERT_EQ(d.points.cols(), 16);
  ASSERT_EQ(d.triangles.size(), 12u);
  for (std::size_t t = 0; t < d.triangles.size(); ++t) {
    const LinearRgb want = t < 6 ? red : blue;  // two triangles per face, in face order
    for (std::uint32_t p : d.triangles[t]) {
      EXPECT_EQ(d.colors[p].r, want.r) << t;
      EXPECT_EQ(d.colors[p].b, want.b) << t;
    }
  }
  // Every point is a copy of a mesh vertex.
  for (Eigen::Index j = 0; j < d.points.cols(); ++j)
    EXPECT_EQ(d.points.col(j).cwiseAbs(), Eigen::Vector3d::Ones());
}

}  // namespace
}  // namespace ndr
