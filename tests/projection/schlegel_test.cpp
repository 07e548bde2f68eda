// Schlegel diagrams (scene/schlegel_view.h): the chosen facet is the diagram's outer boundary,
// so every vertex of the polytope projects inside the convex hull of the facet's image.
#include <gtest/gtest.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/projection/view_transform.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <algorithm>
#include <string>
#include <vector>

namespace ndr {
namespace {

using Point = Eigen::Vector2d;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain: the hull counter-clockwise, without collinear points.
std::vector<Point> convex_hull(std::vector<Point> p) {
  std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Point> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Image-plane units of order 1: rounding of the chain's few operations is far below this, and a
// vertex on the boundary (a corner of the facet itself) counts as inside.
constexpr double kInside = 1e-9;

void expect_facet_is_the_boundary(const std::string& dim, const std::string& shape,
                                  const std::string& facet) {
  const Scene scene = build_scene(
      parse_scene(R"({"dim": )" + dim + R"(, "camera": {"schlegel": {"facet": )" + facet +
                      R"(}, "keys": [{"frame": 0, "rotations": [[0, 2, 25], [1, 2, 20]]}]},
          "objects": [{"shape": ")" +
                      shape + R"(", "keys": [{"frame": 0, "rotations": [[0, 1, 10]]}]}]})",
                  "schlegel_test.json"));
  ASSERT_TRUE(scene.camera.schlegel);
  const SceneObject& object = scene.objects[0];
  const ProjectionChain chain(scene.camera, scene.dim);
  const AffineMap map = view_from_object(scene, object, 0);
  std::vector<Point> images;
  for (Eigen::Index v = 0; v < object.mesh.vertices.cols(); ++v) {
    const auto p = chain.project(map.linear * object.mesh.vertices.col(v) + map.offset);
    ASSERT_TRUE(p) << shape << " vertex " << v << " is behind an eye";
    images.push_back(p->image);
  }
  std::vector<Point> facet_images;
  for (const std::uint32_t v : scene.camera.schlegel->facet_vertices)
    facet_images.push_back(images[v]);
  const std::vector<Point> hull = convex_hull(facet_images);
  ASSERT_GE(hull.size(), 3u) << shape;
  for (std::size_t v = 0; v < images.size(); ++v)
    for (std::size_t i = 0; i < hull.size(); ++i)
      EXPECT_GE(cross(hull[i], hull[(i + 1) % hull.size()], images[v]), -kInside)
          << shape << " facet " << facet << ": vertex " << v << " is outside the facet's image";
}

TEST(SchlegelView, TheFourCubesFacetIsTheOuterBoundary) {
  for (const char* facet : {"0", "3", "7"}) expect_facet_is_the_boundary("4", "hypercube", facet);
}

TEST(SchlegelView, TheFiveSimplexsFacetIsTheOuterBoundary) {
  expect_facet_is_the_boundary("5", "simplex", "0");
  expect_facet_is_the_boundary("5", "simplex", "4");
}

TEST(SchlegelView, OtherPolytopesFacetsAreTheOuterBoundary) {
  expect_facet_is_the_boundary("4", "cross-polytope", "5");
  expect_facet_is_the_boundary("4", "24-cell", "0");
  expect_facet_is_the_boundary("4", "120-cell", "17");
}

TEST(SchlegelView, TheEyeIsOnTheFacetsOutwardNormalJustOutsideIt) {
  // The 4-cube's facet 7 is w = −½ (u = −e₄), its centroid c = −½·e₄ and a = ½; no other facet's
  // half-space ends along −e₄, so ε = a = ½ and the eye is at −e₄ in the world.
  const Scene scene = build_scene(parse_scene(
      R"({"dim": 4, "camera": {"schlegel": {"facet": 7}}, "objects": [{"shape": "hypercube"}]})",
      "schlegel_test.json"));
  const ProjectionChain chain(scene.camera, scene.dim);
  EXPECT_NEAR(chain.eye_distance(0), 1.0, 1e-12);  // a + ε, from the facet's plane's origin
  const Pose camera = world_from_camera(scene, 0);
  // The eye, −d·eₙ in view coordinates, in the world:
  const Eigen::VectorXd eye =
      camera.rotation * (-chain.eye_distance(0) * Eigen::Vector4d::UnitW()) + camera.translation;
  EXPECT_TRUE(eye.isApprox(Eigen::Vector4d(0, 0, 0, -1), 1e-12)) << eye.transpose();
}

}  // namespace
}  // namespace ndr
