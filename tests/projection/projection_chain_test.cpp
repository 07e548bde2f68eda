// ProjectionChain: the paper's perspective chain (eqs. 14-15, method.md §3) worked by hand,
// orthographic projection, and near-plane clipping.
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/projection/projection_chain.h>

#include <optional>
#include <random>
#include <span>
#include <vector>

namespace ndr {
namespace {

Camera perspective(std::vector<ProjectionStep> steps) {
  Camera c;
  c.steps = std::move(steps);
  return c;
}

// Tolerance 1e-14: a handful of double operations on numbers of order 1.
constexpr double kTight = 1e-14;

TEST(ProjectionChain, HandWorkedFourDPoint) {
  // y = (1, 2, 3, 4). Step 4 → 3 with f = 2, d = 3:  y' = 2·(1, 2, 3)/(4 + 3) = (2/7, 4/7, 6/7).
  // Step 3 → 2 with f = 1.5, d = 5:  y'' = 1.5·(2/7, 4/7)/(6/7 + 5) = 1.5·(2, 4)/41 = (3/41, 6/41).
  // Depth: the eye distances of the removed coordinates, (4 + 3) + (6/7 + 5) = 90/7.
  const ProjectionChain chain(perspective({{2.0, 3.0}, {1.5, 5.0}}), 4);
  const auto p = chain.project(Eigen::Vector4d(1, 2, 3, 4));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->image.x(), 3.0 / 41.0, kTight);
  EXPECT_NEAR(p->image.y(), 6.0 / 41.0, kTight);
  EXPECT_NEAR(p->depth, 90.0 / 7.0, kTight);
}

TEST(ProjectionChain, ThreeDIsTheUsualPinhole) {
  // n = 3, one step: (x, y, z) → f·(x, y)/(z + d), depth z + d.
  const ProjectionChain chain(perspective({{2.0, 4.0}}), 3);
  const auto p = chain.project(Eigen::Vector3d(1, -1, 1));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->image.x(), 0.4, kTight);
  EXPECT_NEAR(p->image.y(), -0.4, kTight);
  EXPECT_NEAR(p->depth, 5.0, kTight);
}

TEST(ProjectionChain, TwoDIsTheIdentity) {
  const ProjectionChain chain(perspective({}), 2);
  const auto p = chain.project(Eigen::Vector2d(0.25, -3));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->image, Eigen::Vector2d(0.25, -3));
  EXPECT_EQ(p->depth, 0.0);
}

TEST(ProjectionChain, OneStepServesEveryAxis) {
  // A single step is used for all n − 2 steps: 5 → 4 → 3 → 2 with f = 1, d = 2.
  const ProjectionChain chain(perspective({{1.0, 2.0}}), 5);
  EXPECT_EQ(chain.step_count(), 3);
  const auto p = chain.project((Eigen::VectorXd(5) << 1, 1, 0, 0, 0).finished());
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->image.x(), 1.0 / 8.0, kTight);  // halved at each of the three steps
  EXPECT_NEAR(p->depth, 6.0, kTight);
}

TEST(ProjectionChain, WrongStepCountIsAnInputError) {
  EXPECT_THROW(ProjectionChain(perspective({{1, 3}, {1, 3}}), 5), InputError);
  EXPECT_THROW(ProjectionChain(perspective({}), 4), InputError);
  EXPECT_THROW(ProjectionChain(perspective({}), 1), InputError);
}

TEST(ProjectionChain, OrthographicScalesAndDrops) {
  Camera c = perspective({{2.0, 3.0}, {0.5, 1.0}});
  c.kind = ProjectionKind::kOrthographic;
  const ProjectionChain chain(c, 4);
  // y'_k = f·y_k: (1, 2, 3) · 2 = (2, 4, 6), then (2, 4) · 0.5 = (1, 2). Nothing is behind an eye:
  // the last coordinate −100 would be far behind a perspective eye.
  const auto p = chain.project(Eigen::Vector4d(1, 2, 3, -100));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->image.x(), 1.0, kTight);
  EXPECT_NEAR(p->image.y(), 2.0, kTight);
  EXPECT_NEAR(p->depth, (-100 + 3) + (6 + 1), kTight);
}

TEST(ProjectionChain, PointBehindAnEyeHasNoImage) {
  const ProjectionChain chain(perspective({{1.0, 3.0}, {1.0, 3.0}}), 4);
  EXPECT_FALSE(chain.project(Eigen::Vector4d(0, 0, 0, -3)));   // at the first eye
  EXPECT_FALSE(chain.project(Eigen::Vector4d(0, 0, 0, -5)));   // behind it
  EXPECT_FALSE(chain.project(Eigen::Vector4d(0, 0, -20, 0)));  // behind the second eye only
  EXPECT_TRUE(chain.project(Eigen::Vector4d(0, 0, 0, -2.9)));  // just in front
}

TEST(ProjectionChain, SegmentInFrontMatchesItsEnds) {
  const ProjectionChain chain(perspective({{1.5, 3.0}, {1.0, 4.0}}), 4);
  const Eigen::VectorXd a = Eigen::Vector4d(0.3, -0.2, 0.5, 0.9),
                        b = Eigen::Vector4d(-0.7, 0.4, -0.1, -0.6);
  const auto s = chain.project_segment(a, b);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->clipped);
  EXPECT_NEAR((s->a.image - chain.project(a)->image).norm(), 0, kTight);
  EXPECT_NEAR((s->b.image - chain.project(b)->image).norm(), 0, kTight);
}

TEST(ProjectionChain, EdgeCrossingBehindTheEyeIsClippedAtTheNearPlane) {
  // f = 1, d = 3: the eye of step 4 → 3 is at y4 = −3 and near_4 = 0.01·3 = 0.03.
  // a = (1, 0, 0, 0) is in front (w = 3); b = (1, 0, 0, −10) is behind (w = −7).
  // The segment meets w = 0.03 at t = (3 − 0.03)/10 = 0.297, i.e. the point (1, 0, 0, −2.97),
  // which projects to (1/0.03, 0, 0) and, with the second step (d = 3), to (1/0.03)/3 = 100/9.
  const ProjectionChain chain(perspective({{1.0, 3.0}}), 4);
  EXPECT_DOUBLE_EQ(chain.near_distance(0), 0.03);
  const auto s = chain.project_segment(Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d(1, 0, 0, -10));
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->clipped);
  EXPECT_NEAR(s->a.image.x(), 1.0 / 9.0, kTight);  // (1/3)/3
  EXPECT_NEAR(s->b.image.x(), 100.0 / 9.0, 1e-12);
  EXPECT_NEAR(s->b.image.y(), 0.0, kTight);
  EXPECT_TRUE(std::isfinite(s->b.depth));
  // Reversed, the same segment.
  const auto r = chain.project_segment(Eigen::Vector4d(1, 0, 0, -10), Eigen::Vector4d(1, 0, 0, 0));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->a.image.x(), 100.0 / 9.0, 1e-12);
}

TEST(ProjectionChain, EdgeWhollyBehindAnEyeIsDropped) {
  const ProjectionChain chain(perspective({{1.0, 3.0}}), 4);
  EXPECT_FALSE(chain.project_segment(Eigen::Vector4d(1, 0, 0, -4), Eigen::Vector4d(-1, 2, 0, -9)));
}

TEST(ProjectionChain, ClippingInTheSecondStep) {
  // In front of the first eye, crossing the second: y3 runs from 0 to −20 while y4 = 0.
  // After step 1 (f = 1, d = 3) the y3 coordinates are 0 and −20/3; the second eye (d = 3,
  // near 0.03) clips at y3' = −2.97, a fraction 2.97/(20/3) of the way.
  const ProjectionChain chain(perspective({{1.0, 3.0}}), 4);
  const auto s = chain.project_segment(Eigen::Vector4d(3, 0, 0, 0), Eigen::Vector4d(3, 0, -20, 0));
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->clipped);
  // y1 after step 1 is 1 at both ends; after clipping and step 2 it is 1/0.03.
  EXPECT_NEAR(s->b.image.x(), 1.0 / 0.03, 1e-9);
}

TEST(ProjectionChain, ColumnsAtOnceGiveEachPointsBits) {
  // project_columns runs every step across all the points at once; each point must come out as
  // project_in_place makes it, bit for bit (the same operations in the same order), including
  // which points are behind an eye — with perspective and orthographic steps.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
  for (const ProjectionKind kind : {ProjectionKind::kPerspective, ProjectionKind::kOrthographic}) {
    Camera camera = perspective({{1.3, 3.0}, {0.9, 2.5}, {1.1, 4.0}, {1.0, 3.5}});
    camera.kind = kind;
    const ProjectionChain chain(camera, 6);
    Eigen::MatrixXd block(6, 333);  // an odd count: the loops' ends
    for (Eigen::Index j = 0; j < block.cols(); ++j)
      for (Eigen::Index k = 0; k < 6; ++k) block(k, j) = coordinate(rng);
    Eigen::MatrixXd rows;
    std::vector<std::optional<ProjectedPoint>> out(static_cast<std::size_t>(block.cols()));
    chain.project_columns(block, rows, out);
    int behind = 0;
    for (Eigen::Index j = 0; j < block.cols(); ++j) {
      Eigen::VectorXd y = block.col(j);
      const auto one = chain.project_in_place(std::span<double>(y.data(), 6));
      const auto& many = out[static_cast<std::size_t>(j)];
      ASSERT_EQ(one.has_value(), many.has_value()) << j;
      behind += !one;
      if (!one) continue;
      EXPECT_EQ(one->image.x(), many->image.x()) << j;
      EXPECT_EQ(one->image.y(), many->image.y()) << j;
      EXPECT_EQ(one->depth, many->depth) << j;
    }
    // Eyes 2.5 to 4 away and coordinates up to 4: many points are behind one in perspective.
    if (kind == ProjectionKind::kPerspective) EXPECT_GT(behind, 20);
    if (kind == ProjectionKind::kOrthographic) EXPECT_EQ(behind, 0);
  }
}

}  // namespace
}  // namespace ndr
