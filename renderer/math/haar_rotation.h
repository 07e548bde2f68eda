#pragma once
// Haar-random rotations from a seeded generator that gives the same numbers on every machine.
//
// PortableRandom: xoshiro256** (Blackman and Vigna 2018) seeded through splitmix64, so the integer
// stream is fixed by the seed alone; uniform() is the top 53 bits / 2⁵³ in [0, 1); normal() is the
// Box–Muller transform of two uniforms, √(−2 ln(1 − u₁))·cos(2πu₂) and the matching sin, cached in
// pairs. (std::normal_distribution is not used: its algorithm is implementation-defined, so the
// same seed gives different numbers with different standard libraries.) The normals go through the
// C library's log, cos and sin, which are not required to round identically everywhere; on the
// platforms ndrender builds on they agree to an ulp, and the tests pin the values to 1e-12.
//
// haar_rotation(n, random): a rotation distributed by the Haar measure of SO(n) (Mezzadri 2007,
// "How to generate random matrices from the classical compact groups"): the QR decomposition of an
// n×n matrix G of independent standard normals, G = QR, with the sign fix Q ← Q·diag(sign Rᵢᵢ) that
// makes the factorisation unique (R with a positive diagonal), so that Q is Haar on O(n); then, if
// det Q = −1, the last column is negated (right-multiplying by diag(1, …, 1, −1) maps the Haar
// measure on the coset of reflections to that on SO(n)). Each column, in particular the first, is
// then uniform on the sphere S^{n−1}. G is filled column by column from the stream.

#include <Eigen/Dense>
#include <cstdint>

namespace ndr {

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed);
  std::uint64_t next();  // xoshiro256**
  double uniform();      // [0, 1)
  double normal();       // standard normal

 private:
  std::uint64_t s_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

Eigen::MatrixXd haar_rotation(int n, PortableRandom& random);

}  // namespace ndr
