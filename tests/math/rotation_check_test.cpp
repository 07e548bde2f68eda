// Tests of check_rotation (eq. 1) and nearest_rotation: each bad input gets its typed error and a
// one-line message that says what is wrong.
#include <gtest/gtest.h>
#include <ndrender/math/rotation_check.h>

#include <limits>

#include "rotation_test_support.h"

namespace ndr {
namespace {

using rotation_testing::max_abs_diff;
using rotation_testing::orthogonality_residual;
using rotation_testing::random_rotation;
using rotation_testing::seeded_engine;

// Runs check_rotation and returns the error it throws (fails the test if none).
RotationError error_of(const Eigen::MatrixXd& r, const SourceLocation& where = {}) {
  try {
    check_rotation(r, RotationTolerance{}, where);
  } catch (const RotationError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    return e;
  }
  ADD_FAILURE() << "no RotationError";
  return RotationError(RotationError::Kind::kEmpty, where, "none");
}

SourceLocation file(const std::string& name) {
  SourceLocation where;
  where.file = name;
  return where;
}

TEST(CheckRotation, AcceptsRotations) {
  auto rng = seeded_engine();
  for (int n : {1, 2, 3, 10, 50}) EXPECT_NO_THROW(check_rotation(random_rotation(n, rng)));
}

TEST(CheckRotation, Empty) {
  EXPECT_EQ(error_of(Eigen::MatrixXd()).kind(), RotationError::Kind::kEmpty);
}

TEST(CheckRotation, NotSquare) {
  const RotationError e = error_of(Eigen::MatrixXd::Zero(2, 3), file("A.txt"));
  EXPECT_EQ(e.kind(), RotationError::Kind::kNotSquare);
  EXPECT_STREQ(e.what(),
               "A.txt: the matrix is 2x3, not square (a rotation is n x n: n lines of n numbers)");
}

TEST(CheckRotation, NonFinite) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(3, 3);
  r(1, 2) = std::numeric_limits<double>::quiet_NaN();
  RotationError e = error_of(r);
  EXPECT_EQ(e.kind(), RotationError::Kind::kNonFinite);
  EXPECT_NE(std::string(e.what()).find("(row 2, column 3) is NaN"), std::string::npos) << e.what();
  r(1, 2) = -std::numeric_limits<double>::infinity();
  e = error_of(r);
  EXPECT_NE(std::string(e.what()).find("is Inf"), std::string::npos) << e.what();
}

TEST(CheckRotation, NotOrthogonalReportsTheResidual) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(3, 3);
  r(0, 1) = 1e-3;  // RᵀR − I has 1e-3 off the diagonal
  const RotationError e = error_of(r);
  EXPECT_EQ(e.kind(), RotationError::Kind::kNotOrthogonal);
  EXPECT_NEAR(e.residual(), 1e-3, 1e-12);
  EXPECT_NE(std::string(e.what()).find("= 0.001 exceeds the tolerance 3e-09"), std::string::npos)
      << e.what();
}

TEST(CheckRotation, ToleranceScalesWithDimension) {
  // 1e-9 per unit of dimension: 5e-9 off passes in 8-D (limit 8e-9), fails in 2-D (2e-9).
  Eigen::MatrixXd r8 = Eigen::MatrixXd::Identity(8, 8);
  r8(0, 0) += 2.5e-9;  // (RᵀR)₀₀ − 1 ≈ 5e-9
  EXPECT_NO_THROW(check_rotation(r8));
  Eigen::MatrixXd r2 = Eigen::MatrixXd::Identity(2, 2);
  r2(0, 0) += 2.5e-9;
  EXPECT_THROW(check_rotation(r2), RotationError);
  RotationTolerance loose;
  loose.orthogonality = 1e-6;
  EXPECT_NO_THROW(check_rotation(r2, loose));
}

TEST(CheckRotation, ReflectionIsNamed) {
  auto rng = seeded_engine();
  Eigen::MatrixXd r = random_rotation(5, rng);
  r.col(3) *= -1;
  const RotationError e = error_of(r);
  EXPECT_EQ(e.kind(), RotationError::Kind::kReflection);
  EXPECT_NE(std::string(e.what()).find("reflection"), std::string::npos);
}

TEST(NearestRotation, RepairsASlightlyOffMatrix) {
  auto rng = seeded_engine();
  std::normal_distribution<double> normal;
  for (int n : {2, 3, 8, 20}) {
    const Eigen::MatrixXd r = random_rotation(n, rng);
    const Eigen::MatrixXd noise = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
    const Eigen::MatrixXd off = r + 1e-6 * noise;
    EXPECT_THROW(check_rotation(off), RotationError);
    const Eigen::MatrixXd fixed = nearest_rotation(off);
    EXPECT_NO_THROW(check_rotation(fixed));
    EXPECT_LE(orthogonality_residual(fixed), 1e-14 * n);
    // First-order perturbation: the polar factor moves by at most about the noise size.
    EXPECT_LE(max_abs_diff(fixed, r), 1e-5);
    // A rotation is its own nearest rotation.
    EXPECT_LE(max_abs_diff(nearest_rotation(r), r), 1e-14 * n);
  }
}

TEST(NearestRotation, RejectsReflectionsAndBadShapes) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(3, 3);
  r(0, 0) = -1.001;
  EXPECT_THROW(nearest_rotation(r), RotationError);
  EXPECT_THROW(nearest_rotation(Eigen::MatrixXd::Zero(3, 2)), RotationError);
}

}  // namespace
}  // namespace ndr
