// PlaneGeodesic (math/plane_geodesic.h): the Grassmann geodesic of Buja et al. 2005 between two
// d-planes. The principal angles to the target shrink linearly, the frame does not spin within its
// plane, the rotation form Q(x) = exp(x·L) carries Fa to F(x), and the degenerate cases (equal
// planes, a shared direction, d = 1) hold.
#include <gtest/gtest.h>
#include <ndrender/math/plane_geodesic.h>
#include <ndrender/math/rotation_power.h>

#include <cmath>

#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::random_rotation;
using rotation_testing::seeded_engine;

Eigen::MatrixXd frame_of(const Eigen::MatrixXd& r, int d) { return r.leftCols(d); }

// The within-plane spin between F(x) and F(x + h): the skew part of F(x)ᵀF(x + h), over h. For the
// spin-free geodesic F(x)ᵀF(x + h) = U·diag(cos hτ)·Uᵀ is symmetric for every h, so this measures
// the spin with no truncation error; a path that turns the picture at rate ω gives about ω.
double spin_rate(const Eigen::MatrixXd& f0, const Eigen::MatrixXd& f1, double h) {
  const Eigen::MatrixXd m = f0.transpose() * f1;
  return 0.5 * (m - m.transpose()).cwiseAbs().maxCoeff() / h;
}

TEST(PlaneGeodesic, PrincipalAnglesToTheTargetShrinkLinearly) {
  auto rng = seeded_engine();
  for (const int n : {3, 5, 10})
    for (const int d : {1, 2, 3}) {
      if (d >= n) continue;
      const Eigen::MatrixXd fa = frame_of(random_rotation(n, rng), d);
      const Eigen::MatrixXd fz = frame_of(random_rotation(n, rng), d);
      const PlaneGeodesic g(fa, fz);
      EXPECT_LT((g.frame(0) - fa).cwiseAbs().maxCoeff(), 1e-14);
      for (const double x : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
        const Eigen::MatrixXd f = g.frame(x);
        // Orthonormal to rounding, and the angles to Fz are (1 − x)·τ (1e-10: atan2 of rounded
        // residuals, far above the 1e-15 rounding of the products).
        EXPECT_LT((f.transpose() * f - Eigen::MatrixXd::Identity(d, d)).cwiseAbs().maxCoeff(),
                  1e-13);
        const Eigen::VectorXd left = principal_angles(f, fz);
        EXPECT_LT((left - (1 - x) * g.angles()).cwiseAbs().maxCoeff(), 1e-10)
            << "n " << n << " d " << d << " x " << x;
        // and the angles from Fa are x·τ.
        EXPECT_LT((principal_angles(fa, f) - x * g.angles()).cwiseAbs().maxCoeff(), 1e-10);
      }
      EXPECT_NEAR(g.length(), g.angles().norm(), 0);
      EXPECT_LE(g.angles().maxCoeff(), std::numbers::pi / 2 + 1e-15);
    }
}

TEST(PlaneGeodesic, DoesNotSpinWithinThePlaneWhereTheRotationGeodesicDoes) {
  auto rng = seeded_engine();
  const int n = 6, d = 2;
  const Eigen::MatrixXd ra = random_rotation(n, rng), rz = random_rotation(n, rng);
  const PlaneGeodesic g(frame_of(ra, d), frame_of(rz, d));
  const double h = 1e-3;
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    const double x = k / 100.0;
    worst = std::max(worst, spin_rate(g.frame(x), g.frame(x + h), h));
  }
  EXPECT_LT(worst, 1e-10);
  // The paper's rotation geodesic between the same poses spins (so the measure can fail).
  const RotationPower relative(rz * ra.transpose());
  double rotation_spin = 0;
  for (int k = 0; k < 100; ++k) {
    const double x = k / 100.0;
    rotation_spin = std::max(rotation_spin, spin_rate(frame_of(relative.power(x) * ra, d),
                                                      frame_of(relative.power(x + h) * ra, d), h));
  }
  EXPECT_GT(rotation_spin, 1e-3);
}

TEST(PlaneGeodesic, TurnCarriesTheFrameAndFixesTheRest) {
  auto rng = seeded_engine();
  const int n = 7, d = 3;
  const Eigen::MatrixXd fa = frame_of(random_rotation(n, rng), d);
  const Eigen::MatrixXd fz = frame_of(random_rotation(n, rng), d);
  const PlaneGeodesic g(fa, fz);
  const RelativeTurn q = g.turn();
  for (const double x : {0.25, 0.5, 1.0})
    EXPECT_LT((q.at(x) * fa - g.frame(x)).cwiseAbs().maxCoeff(), 1e-13) << x;
  // Anything orthogonal to both planes stays.
  Eigen::MatrixXd both(n, 2 * d);
  both << fa, fz;
  const Eigen::MatrixXd complement =
      Eigen::JacobiSVD<Eigen::MatrixXd>(both, Eigen::ComputeFullU).matrixU().rightCols(n - 2 * d);
  EXPECT_LT((q.at(0.6) * complement - complement).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT(principal_angles(q.at(1.0) * fa, fz).maxCoeff(), 1e-7);
}

TEST(PlaneGeodesic, EqualPlanesSharedDirectionsAndLines) {
  auto rng = seeded_engine();
  const Eigen::MatrixXd r = random_rotation(5, rng);
  // The same plane in another frame: length 0, and the frame stays what it was.
  const Eigen::MatrixXd fa = r.leftCols(2);
  Eigen::MatrixXd turned(5, 2);
  turned << fa.col(1), -fa.col(0);
  const PlaneGeodesic same(fa, turned);
  EXPECT_LT(same.length(), 1e-12);
  EXPECT_LT((same.frame(0.5) - fa).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(same.turn().angles().size(), 0);
  // Planes sharing one direction turn by one angle: e0 ∧ e1 → e0 ∧ (e1 cos 30° + e3 sin 30°).
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(5, 2), b = Eigen::MatrixXd::Zero(5, 2);
  a(0, 0) = a(1, 1) = 1;
  b(0, 0) = 1;
  b(1, 1) = std::cos(std::numbers::pi / 6);
  b(3, 1) = std::sin(std::numbers::pi / 6);
  const PlaneGeodesic shared(a, b);
  EXPECT_NEAR(shared.length(), std::numbers::pi / 6, 1e-15);
  EXPECT_EQ(shared.turn().angles().size(), 1);
  // d = 1: the great circle between two lines (the shorter way round, ≤ 90°).
  const Eigen::MatrixXd e0 = Eigen::MatrixXd::Identity(3, 3).col(0);
  const Eigen::MatrixXd e1 = -Eigen::MatrixXd::Identity(3, 3).col(1);
  const PlaneGeodesic line(e0, e1);
  EXPECT_NEAR(line.length(), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(std::abs(line.frame(0.5)(1, 0)), std::sqrt(0.5), 1e-15);
}

}  // namespace
}  // namespace ndr
