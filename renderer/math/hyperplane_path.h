#pragma once
// HyperplanePath: a moving cut, the hyperplane H(t) = {x : n(t)·x = d(t)} with |n(t)| = 1, through
// any number of keys, timed like a pose (pose_path.h).
//
// Between keys a and b, with x = (t − t_a)/(t_b − t_a) and x' = ease_b(x) (easing.h, the easing of
// the key that ends the segment):
//   n(t) = R_{a→b}(x'θ) · n_a,   d(t) = (1 − x')·d_a + x'·d_b,
// where R_{a→b} is the rotation by θ = arccos(n_a·n_b) in the plane of n_a and n_b that takes n_a
// to n_b: the geodesic of eq. 13 restricted to the normal, i.e. the great-circle arc
//   n(t) = (sin((1 − x')θ)·n_a + sin(x'θ)·n_b) / sin θ      (n_a when θ = 0).
// Before the first key and after the last the cut holds. The arc is undefined for opposite
// normals (θ = π): consecutive keys must have n_a·n_b > −1 + kOppositeNormals (the builder
// reports it; (n, d) and (−n, −d) are the same hyperplane, so the second key can be written the
// other way round).

#include <ndrender/math/easing.h>

#include <Eigen/Dense>
#include <vector>

namespace ndr {

struct Hyperplane {
  Eigen::VectorXd normal;  // unit
  double offset = 0;       // the signed distance of H from the origin along `normal`

  // n·x − d: positive on the side the normal points to.
  double signed_distance(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    return normal.dot(x) - offset;
  }
};

struct HyperplaneKey {
  double time = 0;
  Hyperplane plane;  // normal of unit length
  Easing ease{};     // the timing of the segment that ends at this key
};

// The least 1 + n_a·n_b of consecutive keys: closer to opposite, the plane of the turn is lost in
// rounding.
inline constexpr double kOppositeNormals = 1e-9;

class HyperplanePath {
 public:
  HyperplanePath() = default;
  // Preconditions (the scene builder checks them): at least one key, strictly increasing times,
  // unit normals of one dimension, consecutive normals not opposite (kOppositeNormals).
  explicit HyperplanePath(std::vector<HyperplaneKey> keys);

  Hyperplane at(double t) const;
  const std::vector<HyperplaneKey>& keys() const { return keys_; }
  int dim() const {
    return keys_.empty() ? 0 : static_cast<int>(keys_.front().plane.normal.size());
  }

 private:
  std::vector<HyperplaneKey> keys_;
};

}  // namespace ndr
