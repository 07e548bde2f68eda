// GuidedSearch and ProjectionPursuit (math/guided_search.h, projection_pursuit.h): tourr's
// search_geodesic finds hidden structure (four clusters at the corners of a square in a random
// 2-plane of 8-D, by holes, from every seed; three classes apart in 2 of 10 variables, by lda),
// never lowers the index from one target to the next, and is reproducible from its seed.
#include <gtest/gtest.h>
#include <ndrender/math/guided_search.h>
#include <ndrender/math/plane_geodesic.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace ndr {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

struct HiddenSquare {
  Eigen::MatrixXd points;  // 8 × N
  Eigen::MatrixXd plane;   // 8 × 2
};

// 4 × 100 points: clusters at (±2, ±2) (sd 0.3) in a random 2-plane, standard normal noise in the
// other six directions. The data's own seed is fixed; the search seeds vary.
HiddenSquare hidden_square() {
  PortableRandom random(424242);
  const Eigen::MatrixXd basis = random_frame(8, 8, random);
  Eigen::MatrixXd local(8, 400);
  for (int p = 0; p < 400; ++p) {
    const double cx = (p % 2 ? 2.0 : -2.0), cy = ((p / 2) % 2 ? 2.0 : -2.0);
    local(0, p) = cx + 0.3 * random.normal();
    local(1, p) = cy + 0.3 * random.normal();
    for (int i = 2; i < 8; ++i) local(i, p) = random.normal();
  }
  return {basis * local, basis.leftCols(2)};
}

double largest_angle(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return principal_angles(a, b).maxCoeff();
}

void expect_never_decreases(const std::vector<GuidedTarget>& targets, int seed) {
  for (std::size_t m = 1; m < targets.size(); ++m)
    EXPECT_GT(targets[m].index, targets[m - 1].index) << "seed " << seed << " target " << m;
}

TEST(GuidedSearch, HolesFindsTheHiddenSquareFromEverySeed) {
  const HiddenSquare data = hidden_square();
  const ProjectionPursuit holes(PursuitIndex::kHoles, standardised(data.points));
  for (int seed = 1; seed <= 10; ++seed) {
    PortableRandom random(static_cast<std::uint64_t>(seed));
    const Eigen::MatrixXd start = random_frame(8, 2, random);
    const std::vector<GuidedTarget> targets = guided_targets(holes, start, 200, random);
    const double angle = largest_angle(targets.back().frame, data.plane);
    std::printf("[ seed     ] %d: %zu targets, holes %.4f → %.4f, %.2f° from the hidden plane\n",
                seed, targets.size(), targets.front().index, targets.back().index, angle / kDegree);
    // 15°: the bound (the noise makes the best plane differ a little from the hidden one).
    EXPECT_LT(angle, 15 * kDegree) << "seed " << seed;
    expect_never_decreases(targets, seed);
  }
}

TEST(GuidedSearch, LdaSeparatesClassesApartInTwoOfTenVariables) {
  // Three classes of 150 points, their means at the corners of a triangle in variables 3 and 7,
  // standard normal in all ten.
  PortableRandom random(77);
  Eigen::MatrixXd points(10, 450);
  std::vector<std::uint32_t> classes(450);
  for (int p = 0; p < 450; ++p) {
    const int c = p % 3;
    classes[static_cast<std::size_t>(p)] = static_cast<std::uint32_t>(c);
    for (int i = 0; i < 10; ++i) points(i, p) = random.normal();
    points(3, p) += 3 * std::cos(2 * std::numbers::pi * c / 3);
    points(7, p) += 3 * std::sin(2 * std::numbers::pi * c / 3);
  }
  Eigen::MatrixXd plane = Eigen::MatrixXd::Zero(10, 2);
  plane(3, 0) = plane(7, 1) = 1;
  for (const PursuitIndex index : {PursuitIndex::kLda, PursuitIndex::kPda}) {
    const ProjectionPursuit lda(index, standardised(points), classes);
    PortableRandom search(3);
    const std::vector<GuidedTarget> targets =
        guided_targets(lda, random_frame(10, 2, search), 200, search);
    const double angle = largest_angle(targets.back().frame, plane);
    std::printf("[ index    ] %s: %zu targets, %.4f → %.4f, %.2f° from the class plane\n",
                index == PursuitIndex::kLda ? "lda" : "pda", targets.size(), targets.front().index,
                targets.back().index, angle / kDegree);
    EXPECT_LT(angle, 15 * kDegree);
    EXPECT_GT(lda(plane), 0.5);  // the class plane separates them: W is small beside B
    expect_never_decreases(targets, 3);
  }
}

TEST(GuidedSearch, TheSameSeedGivesTheSameTargets) {
  const HiddenSquare data = hidden_square();
  const ProjectionPursuit holes(PursuitIndex::kHoles, standardised(data.points));
  const auto run = [&](std::uint64_t seed) {
    PortableRandom random(seed);
    const Eigen::MatrixXd start = random_frame(8, 2, random);
    return guided_targets(holes, start, 5, random);
  };
  const std::vector<GuidedTarget> a = run(9), b = run(9), c = run(10);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t m = 0; m < a.size(); ++m) EXPECT_EQ(a[m].frame, b[m].frame);
  EXPECT_GT((a.back().frame - c.back().frame).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(ProjectionPursuit, IndicesOnKnownProjections) {
  // Two points at ±e0 at distance 1: holes = (1 − e^{−1/2})/(1 − e^{−1}) in 2-D; cmass = 1 − that.
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3, 2);
  x(0, 0) = 1;
  x(0, 1) = -1;
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(3, 2);
  f(0, 0) = f(1, 1) = 1;
  const double holes = (1 - std::exp(-0.5)) / (1 - std::exp(-1.0));
  EXPECT_NEAR(ProjectionPursuit(PursuitIndex::kHoles, x)(f), holes, 1e-15);
  EXPECT_NEAR(ProjectionPursuit(PursuitIndex::kCentralMass, x)(f), 1 - holes, 1e-15);
}

}  // namespace
}  // namespace ndr
