// The interpolations beyond the paper: log-Euclidean, affine-invariant and
// Bures–Wasserstein, each tested by the properties its definition implies. Reference values use
// general matrix iterations that never diagonalise (Denman–Beavers square roots; the logarithm by
// inverse scaling and squaring with the series of atanh), a different formulation from the
// library's symmetric eigen-decompositions. (Eigen's unsupported MatrixFunctions would do as a
// reference too, but instantiating its Schur–Parlett machinery cost this file ~100 s of compile
// time, the longest of the build.)
#include <gtest/gtest.h>
#include <ndrender/math/gaussian_interpolation.h>

#include <cmath>

#include "gaussian_test_support.h"

namespace ndr {
namespace {

using testing::max_abs_diff;
using testing::random_gaussian;
using testing::seeded_engine;

const int kMethodDims[] = {1, 2, 3, 4, 6, 8};
const double kMethodXs[] = {-0.5, 0.0, 0.3, 0.5, 1.0, 1.7};

// Entries O(1), eigenvalues in [0.5, 3] (condition ≤ 6, raised to the powers used here ≤ ~40):
// the reference iterations below are accurate to ~1e-13 on these inputs (a few roundings per
// step, amplified by at most 2⁶ in the logarithm's squaring); 1e-9 is loose enough for them and
// still far below any formula error (which would be O(0.1)).
constexpr double kMethodTol = 1e-9;

// The principal square root by the Denman–Beavers iteration Y ← (Y + Z⁻¹)/2, Z ← (Z + Y⁻¹)/2
// from Y = A, Z = I, which converges quadratically to A^½ (and Z to A^-½) for a matrix with no
// eigenvalue on the closed negative real axis; it uses only products and inverses.
Eigen::MatrixXd general_sqrt(const Eigen::MatrixXd& a) {
  Eigen::MatrixXd y = a;
  Eigen::MatrixXd z = Eigen::MatrixXd::Identity(a.rows(), a.cols());
  for (int k = 0; k < 100; ++k) {
    const Eigen::MatrixXd y_next = 0.5 * (y + z.inverse());
    z = 0.5 * (z + y.inverse());
    const double step = (y_next - y).norm();
    y = y_next;
    if (step <= 1e-15 * y.norm()) break;
  }
  return y;
}

// The principal logarithm by inverse scaling and squaring: log A = 2^k log A^(1/2^k), with square
// roots taken until ‖A^(1/2^k) − I‖ < 1/4, then log B = 2 atanh Z = 2 Σ Z^(2j+1)/(2j+1) with
// Z = (B − I)(B + I)⁻¹ (‖Z‖ ≲ 1/7, so 24 terms leave less than 1e-40).
Eigen::MatrixXd general_log(const Eigen::MatrixXd& a) {
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(a.rows(), a.cols());
  Eigen::MatrixXd b = a;
  double scale = 1;
  while ((b - identity).norm() >= 0.25) {
    b = general_sqrt(b);
    scale *= 2;
  }
  const Eigen::MatrixXd z = (b - identity) * (b + identity).inverse();
  const Eigen::MatrixXd z2 = z * z;
  Eigen::MatrixXd power = z;
  Eigen::MatrixXd sum = z;
  for (int j = 1; j < 24; ++j) {
    power = power * z2;
    sum += power / (2.0 * j + 1);
  }
  return 2 * scale * sum;
}

Eigen::MatrixXd general_inv_sqrt(const Eigen::MatrixXd& a) { return general_sqrt(a).inverse(); }

TEST(ReferenceMatrixFunctions, InvertEachOther) {
  // The reference itself, on a matrix that is not symmetric (eigenvalues 1, 2, 3 in a skewed
  // basis): sqrt² = A, and log of a product of commuting powers adds. 1e-11: a few roundings of
  // entries O(10) per iteration step.
  Eigen::Matrix3d basis;
  basis << 1, 0.3, -0.2, 0.1, 1, 0.4, -0.3, 0.2, 1;
  const Eigen::MatrixXd a = basis * Eigen::Vector3d(1, 2, 3).asDiagonal() * basis.inverse();
  const Eigen::MatrixXd root = general_sqrt(a);
  EXPECT_LT(max_abs_diff(root * root, a), 1e-11);
  EXPECT_LT(max_abs_diff(general_log(a * a), 2 * general_log(a)), 1e-11);
  const Eigen::MatrixXd expected_log =
      basis * Eigen::Vector3d(0, std::log(2.0), std::log(3.0)).asDiagonal() * basis.inverse();
  EXPECT_LT(max_abs_diff(general_log(a), expected_log), 1e-11);
}

// The affine-invariant distance ‖log(Σa^-½ Σb Σa^-½)‖_F.
double affine_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::MatrixXd s = general_inv_sqrt(a);
  return general_log(s * b * s).norm();
}

// The squared Bures–Wasserstein distance: W² = tr Σa + tr Σb − 2 tr (Σa^½ Σb Σa^½)^½.
double bures_wasserstein_squared(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::MatrixXd s = general_sqrt(a);
  return a.trace() + b.trace() - 2 * general_sqrt(s * b * s).trace();
}

TEST(LogEuclidean, CommutesWithTheMatrixLog) {
  auto rng = seeded_engine();
  for (int n : kMethodDims) {
    const Gaussian g0 = random_gaussian(n, rng);
    const Gaussian g1 = random_gaussian(n, rng);
    const GaussianInterpolation interp(g0, g1, GaussianMethod::kLogEuclidean);
    for (double x : kMethodXs) {
      const Eigen::MatrixXd lhs = general_log(interp.at(x).cov);
      const Eigen::MatrixXd rhs = (1 - x) * general_log(g0.cov) + x * general_log(g1.cov);
      EXPECT_LT(max_abs_diff(lhs, rhs), kMethodTol) << "n=" << n << " x=" << x;
    }
  }
}

TEST(LogEuclidean, DeterminantIsGeometric) {
  auto rng = seeded_engine();
  const Gaussian g0 = random_gaussian(5, rng);
  const Gaussian g1 = random_gaussian(5, rng);
  const GaussianInterpolation interp(g0, g1, GaussianMethod::kLogEuclidean);
  for (double x : kMethodXs) {
    // ln det = tr log is linear in log Σ: ln det Σ_x = (1−x) ln det Σ₀ + x ln det Σ₁.
    EXPECT_NEAR(std::log(interp.at(x).cov.determinant()),
                (1 - x) * std::log(g0.cov.determinant()) + x * std::log(g1.cov.determinant()),
                1e-11);
  }
}

TEST(LogEuclidean, CommutingCovariancesGiveTheGeometricPath) {
  Gaussian g0{Eigen::VectorXd::Zero(3), Eigen::Vector3d(4.0, 1.0, 0.5).asDiagonal()};
  Gaussian g1{Eigen::VectorXd::Zero(3), Eigen::Vector3d(1.0, 9.0, 2.0).asDiagonal()};
  const GaussianInterpolation interp(g0, g1, GaussianMethod::kLogEuclidean);
  for (double x : kMethodXs) {
    const Eigen::Vector3d expected(std::pow(4.0, 1 - x) * std::pow(1.0, x),
                                   std::pow(1.0, 1 - x) * std::pow(9.0, x),
                                   std::pow(0.5, 1 - x) * std::pow(2.0, x));
    EXPECT_LT(max_abs_diff(interp.at(x).cov, expected.asDiagonal().toDenseMatrix()), 1e-12);
  }
}

// The midpoint of the affine-invariant geodesic is the matrix geometric mean G = Σ₀ # Σ₁, the
// unique SPD solution of the Riccati equation G Σ₀⁻¹ G = Σ₁.
TEST(AffineInvariant, MidpointSolvesTheRiccatiEquation) {
  auto rng = seeded_engine();
  for (int n : kMethodDims) {
    const Gaussian g0 = random_gaussian(n, rng);
    const Gaussian g1 = random_gaussian(n, rng);
    const Eigen::MatrixXd g =
        GaussianInterpolation(g0, g1, GaussianMethod::kAffineInvariant).at(0.5).cov;
    EXPECT_LT(max_abs_diff(g * g0.cov.inverse() * g, g1.cov), kMethodTol) << "n=" << n;
  }
}

TEST(AffineInvariant, IsAGeodesicOfTheRiemannianDistance) {
  auto rng = seeded_engine();
  for (int n : kMethodDims) {
    const Gaussian g0 = random_gaussian(n, rng);
    const Gaussian g1 = random_gaussian(n, rng);
    const GaussianInterpolation interp(g0, g1, GaussianMethod::kAffineInvariant);
    const double d = affine_distance(g0.cov, g1.cov);
    for (double x : kMethodXs) {
      const Eigen::MatrixXd sx = interp.at(x).cov;
      EXPECT_NEAR(affine_distance(g0.cov, sx), std::abs(x) * d, kMethodTol)
          << "n=" << n << " x=" << x;
      EXPECT_NEAR(affine_distance(sx, g1.cov), std::abs(1 - x) * d, kMethodTol)
          << "n=" << n << " x=" << x;
    }
  }
}

TEST(AffineInvariant, IsInvariantUnderCongruence) {
  auto rng = seeded_engine();
  std::normal_distribution<double> normal;
  const int n = 4;
  const Gaussian g0 = random_gaussian(n, rng);
  const Gaussian g1 = random_gaussian(n, rng);
  // A well-conditioned invertible A = I + small random part.
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n) +
                            0.3 * Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  const Gaussian h0{a * g0.mean, symmetrized(a * g0.cov * a.transpose())};
  const Gaussian h1{a * g1.mean, symmetrized(a * g1.cov * a.transpose())};
  const GaussianInterpolation plain(g0, g1, GaussianMethod::kAffineInvariant);
  const GaussianInterpolation moved(h0, h1, GaussianMethod::kAffineInvariant);
  for (double x : kMethodXs) {
    EXPECT_LT(max_abs_diff(moved.at(x).cov, a * plain.at(x).cov * a.transpose()), kMethodTol)
        << "x=" << x;
  }
}

TEST(AffineInvariant, ReversedPathIsTheSamePath) {
  auto rng = seeded_engine();
  const Gaussian g0 = random_gaussian(5, rng);
  const Gaussian g1 = random_gaussian(5, rng);
  const GaussianInterpolation forward(g0, g1, GaussianMethod::kAffineInvariant);
  const GaussianInterpolation backward(g1, g0, GaussianMethod::kAffineInvariant);
  for (double x : kMethodXs)
    EXPECT_LT(max_abs_diff(forward.at(x).cov, backward.at(1 - x).cov), kMethodTol);
}

// The transport midpoint, with T in its other closed form
// T = Σ₁^½ (Σ₁^½ Σ₀ Σ₁^½)^-½ Σ₁^½ (both are the unique SPD T with TΣ₀T = Σ₁).
TEST(BuresWasserstein, MidpointIsTheTransportMidpoint) {
  auto rng = seeded_engine();
  for (int n : kMethodDims) {
    const Gaussian g0 = random_gaussian(n, rng);
    const Gaussian g1 = random_gaussian(n, rng);
    const Eigen::MatrixXd s1 = general_sqrt(g1.cov);
    const Eigen::MatrixXd t = s1 * general_inv_sqrt(s1 * g0.cov * s1) * s1;
    ASSERT_LT(max_abs_diff(t * g0.cov * t, g1.cov), kMethodTol)
        << "the reference T is not the transport map";
    const Eigen::MatrixXd half = 0.5 * (Eigen::MatrixXd::Identity(n, n) + t);
    const Eigen::MatrixXd expected = half * g0.cov * half;
    const GaussianInterpolation interp(g0, g1, GaussianMethod::kBuresWasserstein);
    EXPECT_LT(max_abs_diff(interp.at(0.5).cov, expected), kMethodTol) << "n=" << n;
  }
}

TEST(BuresWasserstein, IsAGeodesicOfTheWassersteinDistance) {
  auto rng = seeded_engine();
  for (int n : kMethodDims) {
    const Gaussian g0 = random_gaussian(n, rng);
    const Gaussian g1 = random_gaussian(n, rng);
    const GaussianInterpolation interp(g0, g1, GaussianMethod::kBuresWasserstein);
    const double w2 = bures_wasserstein_squared(g0.cov, g1.cov);
    for (double x = 0; x <= 1.0 + 1e-12; x += 0.25) {
      const Eigen::MatrixXd sx = interp.at(x).cov;
      // W²(Σ₀, Σ_x) = x² W² and W²(Σ_x, Σ₁) = (1−x)² W². W² is a difference of traces of O(10):
      // its rounding is ~n·ε·10 ≈ 1e-14 (compared squared: W itself would amplify that to 1e-7).
      EXPECT_NEAR(bures_wasserstein_squared(g0.cov, sx), x * x * w2, 1e-10)
          << "n=" << n << " x=" << x;
      EXPECT_NEAR(bures_wasserstein_squared(sx, g1.cov), (1 - x) * (1 - x) * w2, 1e-10)
          << "n=" << n << " x=" << x;
    }
  }
}

TEST(BuresWasserstein, CommutingCovariancesInterpolateTheSquareRoots) {
  Gaussian g0{Eigen::VectorXd::Zero(3), Eigen::Vector3d(4.0, 1.0, 0.25).asDiagonal()};
  Gaussian g1{Eigen::VectorXd::Zero(3), Eigen::Vector3d(1.0, 9.0, 4.0).asDiagonal()};
  const GaussianInterpolation interp(g0, g1, GaussianMethod::kBuresWasserstein);
  for (double x : kMethodXs) {
    const Eigen::Vector3d root((1 - x) * 2.0 + x * 1.0, (1 - x) * 1.0 + x * 3.0,
                               (1 - x) * 0.5 + x * 2.0);
    if (root.cwiseAbs().minCoeff() == 0) {  // x = −0.5: the second root is 0, Σ is singular
      EXPECT_THROW(interp.at(x), InputError) << "x=" << x;
      continue;
    }
    EXPECT_LT(
        max_abs_diff(interp.at(x).cov, root.array().square().matrix().asDiagonal().toDenseMatrix()),
        1e-12);
  }
}

// Σ₁ = c²·Σ₀: both the paper's method and Bures–Wasserstein keep the axes and move every √λ
// linearly, Σ_x = ((1−x) + xc)² Σ₀.
TEST(GaussianMethods, PaperAndBuresWassersteinAgreeOnAScaling) {
  auto rng = seeded_engine();
  const Gaussian g0 = random_gaussian(4, rng);
  Gaussian g1 = g0;
  g1.cov *= 2.25;
  const GaussianInterpolation paper(g0, g1, GaussianMethod::kPaper);
  const GaussianInterpolation bw(g0, g1, GaussianMethod::kBuresWasserstein);
  for (double x : kMethodXs) {
    const double s = (1 - x) + x * 1.5;
    EXPECT_LT(max_abs_diff(paper.at(x).cov, s * s * g0.cov), kMethodTol);
    EXPECT_LT(max_abs_diff(bw.at(x).cov, s * s * g0.cov), kMethodTol);
  }
}

}  // namespace
}  // namespace ndr
