#include <gtest/gtest.h>
#include <ndrender/geometry/gaussian_ellipsoid_template.h>

#include <cmath>
#include <numbers>

namespace ndr {
namespace {

TEST(GaussianEllipsoidTemplate, CountsMatchTheDocumentedLayout) {
  for (int n : {1, 2, 3, 4, 11}) {
    for (int segments : {4, 8, 64}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", segments = " + std::to_string(segments));
      const WireMesh m = make_gaussian_ellipsoid_template(n, segments);
      const MeshSize size = gaussian_ellipsoid_template_size(n, segments);
      const int planes = n * (n - 1) / 2;
      EXPECT_EQ(m.vertices.cols(), 2 * n + planes * (segments - 4));
      EXPECT_EQ(m.edges.size(), static_cast<std::size_t>(n + planes * segments));
      EXPECT_EQ(size.vertices, m.vertices.cols());
      EXPECT_EQ(size.edges, m.edges.size());
    }
  }
}

TEST(GaussianEllipsoidTemplate, AxesAndCirclesAreUnit) {
  const int n = 4, segments = 16;
  const WireMesh m = make_gaussian_ellipsoid_template(n, segments);
  // Every template point lies on the unit sphere (axis ends and circle points); 1e-15 is rounding
  // of cos² + sin².
  for (Eigen::Index v = 0; v < m.vertices.cols(); ++v)
    EXPECT_NEAR(m.vertices.col(v).norm(), 1.0, 1e-15);
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(m.vertices(k, 2 * k), 1.0);
    EXPECT_EQ(m.vertices(k, 2 * k + 1), -1.0);
    EXPECT_EQ(m.edges[k],
              (Edge{static_cast<std::uint32_t>(2 * k), static_cast<std::uint32_t>(2 * k + 1)}));
  }
  // Circle edges are chords of 2π/segments: length 2 sin(π/segments).
  const double chord = 2 * std::sin(std::numbers::pi / segments);
  for (std::size_t e = n; e < m.edges.size(); ++e)
    EXPECT_NEAR((m.vertices.col(m.edges[e][0]) - m.vertices.col(m.edges[e][1])).norm(), chord,
                1e-14);
  // Each circle lies in its plane: the points of circle (0, 1) have zero coordinates 2 and 3.
  for (int v = 2 * n; v < 2 * n + segments - 4; ++v) {
    EXPECT_EQ(m.vertices(2, v), 0.0);
    EXPECT_EQ(m.vertices(3, v), 0.0);
  }
}

}  // namespace
}  // namespace ndr
