// The stereographic camera (projection_chain.h) against its formula, and the drawn curves of its
// edges (arc_curve.h) against the true image of the great-circle arc.
#include <gtest/gtest.h>
#include <ndrender/projection/arc_curve.h>
#include <ndrender/projection/projection_chain.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace ndr {
namespace {

Camera stereographic(double f, double d) {
  Camera c;
  c.kind = ProjectionKind::kStereographic;
  c.steps = {{1.0, 3.0}, {f, d}};  // the first step's values are the sphere's, not these
  return c;
}

// The formula worked independently: x = y/|y|, x'_k = x_k/(1 + x_4), then the pinhole 3 → 2.
Eigen::Vector2d formula(const Eigen::Vector4d& y, double f, double d) {
  const Eigen::Vector4d x = y / y.norm();
  const Eigen::Vector3d s = x.head<3>() / (1 + x[3]);
  return f * s.head<2>() / (s[2] + d);
}

// A few double operations on numbers of order 1 (the near-pole points are kept out).
constexpr double kFormulaTolerance = 1e-12;

TEST(Stereographic, VertexImagesMatchTheFormula) {
  const unsigned seed = 20261225;
  std::printf("seed %u\n", seed);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const double f = 1.7, d = 9;
  const ProjectionChain chain(stereographic(f, d), 4);
  int checked = 0;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector4d y(normal(rng), normal(rng), normal(rng), normal(rng));
    if (1 + y[3] / y.norm() < 0.1) continue;  // near the pole: the image is far out
    const auto p = chain.project(y * 2.5);    // the radial rule: the length does not matter
    ASSERT_TRUE(p) << "point " << i;
    const Eigen::Vector2d want = formula(y, f, d);
    EXPECT_NEAR(p->image.x(), want.x(), kFormulaTolerance) << "point " << i;
    EXPECT_NEAR(p->image.y(), want.y(), kFormulaTolerance) << "point " << i;
    ++checked;
  }
  EXPECT_GT(checked, 800);
}

TEST(Stereographic, TheOriginAndThePoleHaveNoImage) {
  const ProjectionChain chain(stereographic(1, 9), 4);
  EXPECT_FALSE(chain.project(Eigen::Vector4d::Zero()));
  EXPECT_FALSE(chain.project(Eigen::Vector4d(0, 0, 0, -2)));
  EXPECT_TRUE(chain.project(Eigen::Vector4d(0, 0, 0, 2)));
}

double distance_to_segment(const Eigen::Vector2d& p, const PixelSegment& s) {
  const Eigen::Vector2d a(s.a.x, s.a.y), b(s.b.x, s.b.y);
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

TEST(Stereographic, EdgeCurvesStayWithinAQuarterPixelOfTheTrueArc) {
  const unsigned seed = 7;
  std::printf("seed %u\n", seed);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const ProjectionChain chain(stereographic(1, 9), 4);
  Framing framing;
  framing.width = 1920;
  framing.height = 1080;
  framing.scale = 900;  // the unit circle's image fills the picture's height
  std::vector<double> scratch;
  double worst = 0;
  for (int e = 0; e < 200; ++e) {
    Eigen::Vector4d a, b;
    do {
      for (int k = 0; k < 4; ++k) a[k] = normal(rng), b[k] = normal(rng);
      a.normalize();
      b = (a + 0.6 * b.normalized()).normalized();  // arcs up to about 35°
    } while (a[3] < -0.3 || b[3] < -0.3);           // away from the pole: whole curves
    std::vector<PixelSegment> pieces;
    arc_pieces(chain, framing, a, b, ArcOptions{}, scratch, pieces);
    ASSERT_FALSE(pieces.empty()) << "edge " << e;
    for (std::size_t i = 1; i < pieces.size(); ++i) {  // one unbroken run
      EXPECT_EQ(pieces[i].a.x, pieces[i - 1].b.x) << "edge " << e;
      EXPECT_EQ(pieces[i].a.y, pieces[i - 1].b.y) << "edge " << e;
    }
    for (int i = 0; i <= 100; ++i) {  // the true curve at 101 points, by its own formula
      const double s = i / 100.0;
      const Eigen::Vector4d on_sphere = ((1 - s) * a + s * b).normalized();
      const auto image = chain.project(on_sphere);
      ASSERT_TRUE(image);
      const Eigen::Vector2d p = framing.pixel_from_image(image->image);
      double nearest = std::numeric_limits<double>::infinity();
      for (const PixelSegment& piece : pieces)
        nearest = std::min(nearest, distance_to_segment(p, piece));
      worst = std::max(worst, nearest);
      EXPECT_LE(nearest, 0.25) << "edge " << e << " at s = " << s;
    }
  }
  std::printf("worst distance from the true arc: %.4f px\n", worst);
}

}  // namespace
}  // namespace ndr
