// The paper's Gaussian interpolation (eqs. 16-19, method.md §4), the linear baseline (eq. 20),
// the sign rule and the eigenvector assignment.
#include <gtest/gtest.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/gaussian_interpolation.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "gaussian_test_support.h"

namespace ndr {
namespace {

using testing::max_abs_diff;
using testing::plane_rotation;
using testing::random_gaussian;
using testing::seeded_engine;

const int kDims[] = {1, 2, 3, 4, 5, 6, 7, 8, 16};
const double kXs[] = {-0.5, 0.0, 0.3, 1.0, 1.7};

// Covariance entries are O(1) (eigenvalues in [0.5, 3]) and every step is a backward-stable
// eigen-decomposition or a product of orthonormal matrices: errors are a few n·ε·‖Σ‖ ≈ 1e-14 at
// n = 16. 1e-10 leaves four digits of margin and still catches any wrong formula.
constexpr double kTol = 1e-10;

Gaussian diagonal_gaussian(std::vector<double> lambda) {
  Gaussian g;
  const int n = static_cast<int>(lambda.size());
  g.mean = Eigen::VectorXd::Zero(n);
  g.cov = Eigen::Map<Eigen::VectorXd>(lambda.data(), n).asDiagonal();
  return g;
}

TEST(GaussianInterpolation, EndpointsReturnTheInputsForEveryMethod) {
  auto rng = seeded_engine();
  for (GaussianMethod method : all_gaussian_methods()) {
    for (int n : kDims) {
      const Gaussian g0 = random_gaussian(n, rng);
      const Gaussian g1 = random_gaussian(n, rng);
      const GaussianInterpolation interp(g0, g1, method);
      const Gaussian a = interp.at(0.0);
      const Gaussian b = interp.at(1.0);
      EXPECT_LT(max_abs_diff(a.mean, g0.mean), kTol) << to_string(method) << " n=" << n;
      EXPECT_LT(max_abs_diff(a.cov, g0.cov), kTol) << to_string(method) << " n=" << n;
      EXPECT_LT(max_abs_diff(b.mean, g1.mean), kTol) << to_string(method) << " n=" << n;
      EXPECT_LT(max_abs_diff(b.cov, g1.cov), kTol) << to_string(method) << " n=" << n;
    }
  }
}

TEST(GaussianInterpolation, EigenvaluesFollowEq17) {
  auto rng = seeded_engine();
  for (GaussianMethod method : {GaussianMethod::kPaper, GaussianMethod::kPaperMatched}) {
    for (int n : kDims) {
      const Gaussian g0 = random_gaussian(n, rng);
      const Gaussian g1 = random_gaussian(n, rng);
      const GaussianInterpolation interp(g0, g1, method);
      const EigenMatching& m = interp.matching();
      // The matched lengths are the eigenvalues' roots, descending for N₀ and permuted for N₁.
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> e0(g0.cov), e1(g1.cov);
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(m.lengths0(i) * m.lengths0(i), e0.eigenvalues()(n - 1 - i), kTol);
        EXPECT_NEAR(m.lengths1(i) * m.lengths1(i), e1.eigenvalues()(n - 1 - m.permutation[i]),
                    kTol);
      }
      for (double x : kXs) {
        Eigen::VectorXd expected = ((1 - x) * m.lengths0 + x * m.lengths1).array().square();
        std::sort(expected.begin(), expected.end());
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ex(interp.at(x).cov, Eigen::EigenvaluesOnly);
        EXPECT_LT(max_abs_diff(ex.eigenvalues(), expected), kTol)
            << to_string(method) << " n=" << n << " x=" << x;
      }
    }
  }
}

TEST(GaussianInterpolation, StaysSymmetricPositiveDefinite) {
  auto rng = seeded_engine();
  for (GaussianMethod method : all_gaussian_methods()) {
    for (int n : kDims) {
      const Gaussian g0 = random_gaussian(n, rng);
      const Gaussian g1 = random_gaussian(n, rng);
      const GaussianInterpolation interp(g0, g1, method);
      for (double x = 0; x <= 1.0 + 1e-12; x += 0.125) {
        const Gaussian g = interp.at(x);
        EXPECT_EQ(g.cov, g.cov.transpose()) << to_string(method);
        EXPECT_NO_THROW(check_gaussian(g)) << to_string(method) << " n=" << n << " x=" << x;
      }
    }
  }
}

TEST(GaussianInterpolation, MeanMovesLinearlyEq16) {
  auto rng = seeded_engine();
  const Gaussian g0 = random_gaussian(5, rng);
  const Gaussian g1 = random_gaussian(5, rng);
  for (GaussianMethod method : all_gaussian_methods()) {
    const GaussianInterpolation interp(g0, g1, method);
    for (double x : kXs) {
      // Linear extrapolation of random covariances can leave the positive definite matrices,
      // and at() then refuses (InterpolatedGaussian tests that); the mean is the same in all.
      if (method == GaussianMethod::kLinear && (x < 0 || x > 1)) continue;
      EXPECT_LT(max_abs_diff(interp.at(x).mean, (1 - x) * g0.mean + x * g1.mean), kTol);
    }
  }
}

TEST(GaussianInterpolation, LinearIsEq20) {
  auto rng = seeded_engine();
  const Gaussian g0 = random_gaussian(6, rng);
  const Gaussian g1 = random_gaussian(6, rng);
  const GaussianInterpolation interp(g0, g1, GaussianMethod::kLinear);
  for (double x : kXs) {
    // Entrywise (1−x)a + xb: exact up to one rounding per entry. An extrapolation that is not
    // positive definite is refused instead (with another seed the grid may reach one).
    const Eigen::MatrixXd expected = (1 - x) * g0.cov + x * g1.cov;
    if (Eigen::LLT<Eigen::MatrixXd>(expected).info() != Eigen::Success) {
      EXPECT_THROW(interp.at(x), InputError) << "x=" << x;
      continue;
    }
    EXPECT_LT(max_abs_diff(interp.at(x).cov, expected), 1e-15);
  }
}

// 2-D closed form: axes rotate by xφ, axis lengths move linearly (eqs. 17-19).
TEST(GaussianInterpolation, PaperMatchesTheTwoDClosedForm) {
  const double phi = M_PI / 3;
  Gaussian g0 = diagonal_gaussian({4.0, 1.0});
  Gaussian g1;
  g1.mean = Eigen::Vector2d(1.0, -2.0);
  const Eigen::MatrixXd r = plane_rotation(2, 0, 1, phi);
  g1.cov = r * Eigen::Vector2d(9.0, 0.25).asDiagonal() * r.transpose();
  const GaussianInterpolation interp(g0, g1, GaussianMethod::kPaper);
  for (double x : kXs) {
    const Eigen::MatrixXd rx = plane_rotation(2, 0, 1, x * phi);
    const Eigen::Vector2d l((1 - x) * 2.0 + x * 3.0, (1 - x) * 1.0 + x * 0.5);
    const Eigen::MatrixXd expected = rx * l.array().square().matrix().asDiagonal() * rx.transpose();
    EXPECT_LT(max_abs_diff(interp.at(x).cov, expected), kTol) << "x=" << x;
  }
}

// At φ = 120° both matched pairs are more than π/2 apart: both flip (method.md §4), and the axes
// turn the short way, by −60°, not by +120°.
TEST(GaussianInterpolation, SignRuleTakesTheShortWayRound) {
  const double phi = 2 * M_PI / 3;
  const Gaussian g0 = diagonal_gaussian({4.0, 1.0});
  Gaussian g1 = g0;
  const Eigen::MatrixXd r = plane_rotation(2, 0, 1, phi);
  g1.cov = r * Eigen::Vector2d(9.0, 0.25).asDiagonal() * r.transpose();
  const GaussianInterpolation interp(g0, g1, GaussianMethod::kPaper);
  const double turn = phi - M_PI;
  for (double x : kXs) {
    const Eigen::MatrixXd rx = plane_rotation(2, 0, 1, x * turn);
    const Eigen::Vector2d l((1 - x) * 2.0 + x * 3.0, (1 - x) * 1.0 + x * 0.5);
    const Eigen::MatrixXd expected = rx * l.array().square().matrix().asDiagonal() * rx.transpose();
    EXPECT_LT(max_abs_diff(interp.at(x).cov, expected), kTol) << "x=" << x;
  }
}

TEST(EigenvectorSigns, FlipsNegativeDotsOnly) {
  const Eigen::Vector4d dots(0.9, -0.8, 0.3, -0.7);
  const Eigen::VectorXd s = eigenvector_signs(dots, +1.0);
  EXPECT_EQ(s, Eigen::Vector4d(1, -1, 1, -1));
}

TEST(EigenvectorSigns, ZeroDotIsNotFlipped) {
  EXPECT_EQ(eigenvector_signs(Eigen::Vector2d(0.0, 1.0), +1.0), Eigen::Vector2d(1, 1));
}

TEST(EigenvectorSigns, ReflectionFlipsBackTheSmallestDot) {
  // The naive signs (+, −, +) have product −1: a reflection. The pair with the smallest |d|
  // (0.2) goes back, whichever sign it had.
  EXPECT_EQ(eigenvector_signs(Eigen::Vector3d(0.9, -0.8, 0.2), +1.0), Eigen::Vector3d(1, -1, -1));
  EXPECT_EQ(eigenvector_signs(Eigen::Vector3d(0.9, -0.1, 0.5), +1.0), Eigen::Vector3d(1, 1, 1));
  // An odd permutation before the signs (det_sign −1) turns an even sign pattern into a reflection.
  EXPECT_EQ(eigenvector_signs(Eigen::Vector3d(0.9, 0.8, 0.2), -1.0), Eigen::Vector3d(1, 1, -1));
  // A tie goes to the last pair (the shortest axes).
  EXPECT_EQ(eigenvector_signs(Eigen::Vector3d(0.5, -0.5, 0.5), +1.0), Eigen::Vector3d(1, -1, -1));
}

// A 3-D case where flipping every negative pair would give det(E₁SE₀ᵀ) = −1: E₀ = I and E₁ a
// turn by 160° about u ∝ (1, 1.2, 1.4), whose diagonal cos θ + uᵢ²(1 − cos θ) ≈ (−0.50, −0.30,
// −0.08) is all negative (the product of the signs is invariant under the frames' own sign choices,
// since both have det +1).
TEST(GaussianInterpolation, NaiveFlipsWouldGiveAReflection) {
  const Gaussian g0 = diagonal_gaussian({3.0, 2.0, 1.0});
  const Eigen::MatrixXd e1 =
      Eigen::AngleAxisd(160.0 * M_PI / 180.0, Eigen::Vector3d(1.0, 1.2, 1.4).normalized())
          .toRotationMatrix();
  Gaussian g1 = g0;
  g1.cov = e1 * Eigen::Vector3d(5.0, 1.5, 0.5).asDiagonal() * e1.transpose();
  const GaussianInterpolation interp(g0, g1, GaussianMethod::kPaper);
  const EigenMatching& m = interp.matching();
  // axes1 = E₁·S, so E₁ = axes1·S (S² = I): these are the dots before the sign rule.
  const Eigen::VectorXd dots = (m.axes0.transpose() * (m.axes1 * m.signs.asDiagonal())).diagonal();
  // Precondition of the case: the naive rule (every sᵢ = sign dᵢ) has det −1.
  const double naive = dots.unaryExpr([](double d) { return d < 0 ? -1.0 : 1.0; }).prod();
  ASSERT_LT(naive, 0) << "the test case does not exercise the determinant rule";
  // The rule: exactly the smallest |dᵢ| ends up negative, and both frames are rotations.
  const Eigen::VectorXd matched_dots = (m.axes0.transpose() * m.axes1).diagonal();
  Eigen::Index smallest = 0;
  matched_dots.cwiseAbs().minCoeff(&smallest);
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (i == smallest) {
      EXPECT_LT(matched_dots(i), 0);
    } else {
      EXPECT_GT(matched_dots(i), 0);
    }
  }
  EXPECT_NEAR(m.axes0.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(m.axes1.determinant(), 1.0, 1e-12);
  // The path is a rotation at every x and still ends on N₁.
  for (double x : kXs) {
    const GaussianFrame f = interp.frame_at(x);
    EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12);
    EXPECT_LT(max_abs_diff(f.axes.transpose() * f.axes, Eigen::MatrixXd::Identity(3, 3)), 1e-12);
  }
  EXPECT_LT(max_abs_diff(interp.at(1.0).cov, g1.cov), kTol);
}

TEST(GaussianInterpolation, FrameAtIsTheDrawableFrameOfAt) {
  auto rng = seeded_engine();
  for (GaussianMethod method : all_gaussian_methods()) {
    const Gaussian g0 = random_gaussian(5, rng);
    const Gaussian g1 = random_gaussian(5, rng);
    const GaussianInterpolation interp(g0, g1, method);
    for (double x : {0.0, 0.25, 0.5, 1.0}) {
      const GaussianFrame f = interp.frame_at(x);
      const Eigen::MatrixXd cov =
          f.axes * f.axis_lengths.array().square().matrix().asDiagonal() * f.axes.transpose();
      EXPECT_LT(max_abs_diff(cov, interp.at(x).cov), kTol) << to_string(method) << " x=" << x;
      EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12) << to_string(method);
    }
  }
}

TEST(GaussianInterpolation, RejectsInvalidInputs) {
  const Gaussian g2 = diagonal_gaussian({1.0, 2.0});
  const Gaussian g3 = diagonal_gaussian({1.0, 2.0, 3.0});
  EXPECT_THROW(GaussianInterpolation(g2, g3, GaussianMethod::kPaper), InputError);
  Gaussian not_pd = g2;
  not_pd.cov(1, 1) = -1.0;
  EXPECT_THROW(GaussianInterpolation(g2, not_pd, GaussianMethod::kLinear), InputError);
  Gaussian not_symmetric = g2;
  not_symmetric.cov(0, 1) = 0.5;
  EXPECT_THROW(GaussianInterpolation(not_symmetric, g2, GaussianMethod::kPaper), InputError);
  Gaussian singular = g2;
  singular.cov << 1, 1, 1, 1;
  EXPECT_THROW(GaussianInterpolation(singular, g2, GaussianMethod::kPaper), InputError);
  Gaussian nan = g2;
  nan.mean(0) = std::nan("");
  EXPECT_THROW(GaussianInterpolation(g2, nan, GaussianMethod::kPaper), InputError);
}

TEST(GaussianMethodNames, ParseAndPrintRoundTrip) {
  for (GaussianMethod method : all_gaussian_methods())
    EXPECT_EQ(parse_gaussian_method(to_string(method)), method);
  EXPECT_EQ(gaussian_method_names().size(), all_gaussian_methods().size());
  try {
    parse_gaussian_method("cubic");
    FAIL() << "no error for an unknown method";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("paper, linear"), std::string::npos) << e.what();
  }
}

// --- improved matching: eigenvectors assigned by overlap, not by eigenvalue order -------------

// Σ₀ = diag(2, 1), Σ₁ = diag(1, 2): the same axes with the lengths swapped. By eigenvalue order
// the paper turns the ellipse by 90°; the assignment keeps the axes and only stretches them.
TEST(PaperMatched, KeepsAxesWhenTheEigenvaluesSwap) {
  const Gaussian g0 = diagonal_gaussian({2.0, 1.0});
  const Gaussian g1 = diagonal_gaussian({1.0, 2.0});
  const GaussianInterpolation matched(g0, g1, GaussianMethod::kPaperMatched);
  EXPECT_EQ(matched.matching().permutation, (std::vector<int>{1, 0}));
  for (double x : kXs) {
    const double a = (1 - x) * std::sqrt(2.0) + x * 1.0;
    const double b = (1 - x) * 1.0 + x * std::sqrt(2.0);
    EXPECT_LT(
        max_abs_diff(matched.at(x).cov, Eigen::Vector2d(a * a, b * b).asDiagonal().toDenseMatrix()),
        kTol);
  }
  // The paper's own matching pairs the long axes (x with y) and turns the ellipse by 90°: at
  // x = 0.5 it is diag(2, 1) turned by ±45° (both senses are a quarter turn away; the dots are 0).
  const GaussianInterpolation paper(g0, g1, GaussianMethod::kPaper);
  EXPECT_EQ(paper.matching().permutation, (std::vector<int>{0, 1}));
  const Eigen::MatrixXd half = paper.at(0.5).cov;
  EXPECT_NEAR(half(0, 0), 1.5, kTol);
  EXPECT_NEAR(half(1, 1), 1.5, kTol);
  EXPECT_NEAR(std::abs(half(0, 1)), 0.5, kTol);
  // The matched path passes through the axis-aligned ellipse of half-way lengths instead.
  const double l = (std::sqrt(2.0) + 1.0) / 2;
  EXPECT_LT(max_abs_diff(matched.at(0.5).cov, Eigen::Matrix2d::Identity() * l * l), kTol);
}

TEST(PaperMatched, TiesGoToTheEigenvalueOrder) {
  // A 45° turn: every assignment has the same Σ|d| = √2.
  Eigen::MatrixXd dots = plane_rotation(2, 0, 1, M_PI / 4);
  EXPECT_EQ(match_eigenvectors(dots), (std::vector<int>{0, 1}));
  // Two tied blocks and one that must move.
  Eigen::MatrixXd d(4, 4);
  d << 0.5, 0.5, 0, 0,  //
      0.5, 0.5, 0, 0,   //
      0, 0, 0.1, 0.9,   //
      0, 0, 0.9, 0.1;
  EXPECT_EQ(match_eigenvectors(d), (std::vector<int>{0, 1, 3, 2}));
}

TEST(PaperMatched, AssignmentIsOptimalAgainstExhaustiveSearch) {
  auto rng = seeded_engine();
  std::normal_distribution<double> normal;
  for (int n = 1; n <= 7; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::MatrixXd dots = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
      std::vector<int> perm(n);
      std::iota(perm.begin(), perm.end(), 0);
      double best = -1;
      do {
        double total = 0;
        for (int i = 0; i < n; ++i) total += std::abs(dots(i, perm[i]));
        best = std::max(best, total);
      } while (std::next_permutation(perm.begin(), perm.end()));
      const std::vector<int> found = match_eigenvectors(dots);
      double total = 0;
      std::vector<int> seen(n, 0);
      for (int i = 0; i < n; ++i) {
        total += std::abs(dots(i, found[i]));
        ++seen[found[i]];
      }
      EXPECT_EQ(*std::min_element(seen.begin(), seen.end()), 1) << "not a permutation";
      // The tie-break charge is at most n·1e-10; sums of n O(1) terms round to ~n·1e-16.
      EXPECT_NEAR(total, best, n * 2 * kMatchTieBreak) << "n=" << n;
    }
  }
}

TEST(PaperMatched, NeverWorseThanEigenvalueOrder) {
  auto rng = seeded_engine();
  for (int n : kDims) {
    const Gaussian g0 = random_gaussian(n, rng);
    const Gaussian g1 = random_gaussian(n, rng);
    const GaussianInterpolation paper(g0, g1, GaussianMethod::kPaper);
    const GaussianInterpolation matched(g0, g1, GaussianMethod::kPaperMatched);
    const EigenMatching& p = paper.matching();
    const EigenMatching& m = matched.matching();
    const double paper_total = (p.axes0.transpose() * p.axes1).diagonal().cwiseAbs().sum();
    const double matched_total = (m.axes0.transpose() * m.axes1).diagonal().cwiseAbs().sum();
    EXPECT_GE(matched_total, paper_total - n * 2 * kMatchTieBreak) << "n=" << n;
    EXPECT_NEAR(m.axes1.determinant(), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace ndr

namespace ndr {
namespace {

std::string refusal_at(const GaussianInterpolation& interp, double x) {
  try {
    interp.at(x);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Linear (eq. 20) from I to diag(4, 0.5) is diag(1 + 3x, 1 − x/2): positive definite exactly for
// −1/3 < x < 2. Outside, at() refuses and says at which x and why.
TEST(InterpolatedGaussian, LinearExtrapolationOutOfTheConeIsRefusedNamingX) {
  const GaussianInterpolation interp(diagonal_gaussian({1.0, 1.0}), diagonal_gaussian({4.0, 0.5}),
                                     GaussianMethod::kLinear);
  EXPECT_EQ(refusal_at(interp, 1.5), "");
  EXPECT_EQ(refusal_at(interp, -0.3), "");
  EXPECT_EQ(refusal_at(interp, 3.0),
            "x = 3: the linear interpolation's covariance is not positive definite (smallest "
            "eigenvalue -0.5), so it is no Gaussian; an extrapolation (x outside [0, 1]) can "
            "leave the positive definite matrices");
  EXPECT_NE(refusal_at(interp, -1.0)
                .find("x = -1: the linear interpolation's covariance is not "
                      "positive definite (smallest eigenvalue -2)"),
            std::string::npos);
  EXPECT_NE(refusal_at(interp, 2.0).find("x = 2: "), std::string::npos);  // exactly singular
}

// The paper's axis lengths (eq. 17) from (2, 1) to (3, 2) are (2 + x, 1 + x): Σ is singular
// where one passes through 0 (x = −1, −2) and a Gaussian on either side of it.
TEST(InterpolatedGaussian, PaperAxisLengthThroughZeroIsRefused) {
  for (GaussianMethod method : {GaussianMethod::kPaper, GaussianMethod::kPaperMatched}) {
    const GaussianInterpolation interp(diagonal_gaussian({4.0, 1.0}), diagonal_gaussian({9.0, 4.0}),
                                       method);
    for (double x : {-1.0, -2.0}) {
      EXPECT_NE(refusal_at(interp, x).find("x = " + std::to_string(static_cast<int>(x)) + ": the " +
                                           to_string(method) + " interpolation's covariance is"),
                std::string::npos)
          << to_string(method) << " x=" << x;
    }
    for (double x : {-0.5, -1.5, -3.0}) EXPECT_EQ(refusal_at(interp, x), "") << x;
    // The drawable frame does not refuse: a zero axis is a flat ellipsoid.
    EXPECT_NEAR(interp.frame_at(-1.0).axis_lengths.minCoeff(), 0.0, 1e-15);
  }
}

TEST(InterpolatedGaussian, FarExtrapolationThatOverflowsIsRefused) {
  const GaussianInterpolation interp(diagonal_gaussian({1.0, 2.0}), diagonal_gaussian({3.0, 1.0}),
                                     GaussianMethod::kLogEuclidean);
  EXPECT_EQ(refusal_at(interp, 1e300),
            "x = 1e+300: the interpolated Gaussian overflows double precision");
  // exp(x log 3) underflows the other axis long before it overflows: numerically singular.
  EXPECT_NE(refusal_at(interp, 400).find("numerically singular"), std::string::npos);
}

// The rule on random inputs, every method, x from −3 to 4: at() either returns a valid Gaussian
// (check_gaussian, the rule for inputs) or refuses naming x, and never refuses in [0, 1]. For the
// linear method the refusal is checked against an independent test of definiteness (Cholesky) of
// (1−x)Σ₀ + xΣ₁, away from the boundary (|λ_min| > 1e-9, far above the 1e-14 floor).
TEST(InterpolatedGaussian, EveryResultIsAGaussianOrARefusalNamingX) {
  auto rng = seeded_engine();
  int refused = 0;
  for (GaussianMethod method : all_gaussian_methods()) {
    for (int n : {1, 2, 3, 5, 8}) {
      const Gaussian g0 = random_gaussian(n, rng, 0.1, 3.0);
      const Gaussian g1 = random_gaussian(n, rng, 0.1, 3.0);
      const GaussianInterpolation interp(g0, g1, method);
      for (double x = -3.0; x <= 4.0; x += 0.25) {
        const std::string where =
            to_string(method) + " n=" + std::to_string(n) + " x=" + std::to_string(x);
        const std::string refusal = refusal_at(interp, x);
        if (refusal.empty()) {
          EXPECT_NO_THROW(check_gaussian(interp.at(x))) << where;
        } else {
          ++refused;
          EXPECT_FALSE(x >= 0 && x <= 1) << where << ": " << refusal;
          EXPECT_EQ(refusal.rfind("x = ", 0), 0u) << where << ": " << refusal;
        }
        if (method != GaussianMethod::kLinear) continue;
        const Eigen::MatrixXd linear = (1 - x) * g0.cov + x * g1.cov;
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(linear, Eigen::EigenvaluesOnly);
        if (std::abs(eig.eigenvalues()(0)) < 1e-9) continue;
        const bool definite = Eigen::LLT<Eigen::MatrixXd>(linear).info() == Eigen::Success;
        EXPECT_EQ(refusal.empty(), definite) << where << ": " << refusal;
      }
    }
  }
  EXPECT_GT(refused, 0);  // the grid reaches beyond the cone: the test can see a refusal
}

}  // namespace
}  // namespace ndr
