// Tests of PortableRandom and haar_rotation (math/haar_rotation.h): the stream against an
// independent implementation, rotations in SO(n), and the uniformity of the first column on the
// sphere by Kolmogorov–Smirnov tests of statistics with known distributions.
#include <gtest/gtest.h>
#include <ndrender/math/haar_rotation.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace ndr {
namespace {

TEST(PortableRandom, MatchesTheReferenceStream) {
  // Values from a separate Python implementation of splitmix64 + xoshiro256** (Vigna's reference
  // code), so they pin the algorithm, not just this code's output.
  PortableRandom r(20261215);
  EXPECT_EQ(r.next(), 0xe2a29414acd4b463ULL);
  EXPECT_EQ(r.next(), 0xf88cbddc5a91fc81ULL);
  EXPECT_EQ(r.next(), 0xcf07f5286844d987ULL);
  EXPECT_EQ(r.next(), 0xd1883e4ea33e904dULL);
  PortableRandom u(7);
  EXPECT_EQ(u.uniform(), 0.7005764821796896);  // exact: 53 bits / 2⁵³
  EXPECT_EQ(u.uniform(), 0.2787512294737843);
  PortableRandom g(7);
  // Box–Muller through log, cos and sin of the C library: to an ulp or so, 1e-14 is ample.
  EXPECT_NEAR(g.normal(), -0.2790239910251981, 1e-14);
  EXPECT_NEAR(g.normal(), 1.5277231859624536, 1e-14);
}

TEST(HaarRotation, IsARotationAndTheSameForTheSameSeed) {
  for (const int n : {2, 3, 6, 11}) {
    PortableRandom a(99), b(99);
    const Eigen::MatrixXd q = haar_rotation(n, a);
    EXPECT_LT((q.transpose() * q - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_NEAR(q.determinant(), 1.0, 1e-12);
    EXPECT_EQ(q, haar_rotation(n, b));
  }
}

// The Kolmogorov–Smirnov statistic D = sup |F_N(x) − F(x)| of samples against the CDF F.
double ks_statistic(std::vector<double> samples, const std::function<double(double)>& cdf) {
  std::sort(samples.begin(), samples.end());
  const double count = static_cast<double>(samples.size());
  double d = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double f = cdf(samples[i]);
    d = std::max({d, (i + 1) / count - f, f - i / count});
  }
  return d;
}

TEST(HaarRotation, FirstColumnIsUniformOnTheSphere) {
  // The test: N = 4000 first columns q of Haar rotations (one seed, fixed). For a uniform point on
  // S², each coordinate is uniform on [−1, 1] (Archimedes); on S³, q₁² + q₂² is uniform on [0, 1]
  // (it is Beta(1, 1)). Each statistic's KS distance must stay below the 0.1% critical value
  // 1.95/√N (Kolmogorov's asymptotic distribution). A missing sign fix fails it: Householder QR
  // makes R₁₁ = −sign(g₁₁)·‖g₁‖, so the first column would always have q₁ ≤ 0.
  constexpr int kSamples = 4000;
  const double critical = 1.95 / std::sqrt(static_cast<double>(kSamples));
  PortableRandom random(424242);
  std::vector<std::vector<double>> coordinates(3);
  std::vector<double> pair;
  for (int s = 0; s < kSamples; ++s) {
    const Eigen::VectorXd q3 = haar_rotation(3, random).col(0);
    for (int k = 0; k < 3; ++k) coordinates[k].push_back(q3(k));
    const Eigen::VectorXd q4 = haar_rotation(4, random).col(0);
    pair.push_back(q4(0) * q4(0) + q4(1) * q4(1));
  }
  const auto uniform_pm1 = [](double x) { return std::clamp(0.5 * (x + 1), 0.0, 1.0); };
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(ks_statistic(coordinates[k], uniform_pm1), critical) << "coordinate " << k;
  EXPECT_LT(ks_statistic(pair, [](double x) { return std::clamp(x, 0.0, 1.0); }), critical);
  // And the test can fail: the unfixed sign (|q₁| with a minus) is far from uniform.
  std::vector<double> unfixed;
  for (const double x : coordinates[0]) unfixed.push_back(-std::abs(x));
  EXPECT_GT(ks_statistic(unfixed, uniform_pm1), critical);
}

}  // namespace
}  // namespace ndr
