#include <ndrender/scene/plane_rotation.h>

#include <cmath>
#include <numbers>

namespace ndr {
namespace {

// cos and sin of an angle in degrees, exact at the multiples of 90° (so that a quarter turn is an
// exact permutation matrix, not one with 6e-17 residues).
void cos_sin_degrees(double degrees, double& c, double& s) {
  const double r = std::fmod(degrees, 360.0);
  if (r == std::floor(r) && std::fmod(r, 90.0) == 0) {
    const int q = (static_cast<int>(r / 90.0) % 4 + 4) % 4;
    static const double kC[4] = {1, 0, -1, 0}, kS[4] = {0, 1, 0, -1};
    c = kC[q];
    s = kS[q];
    return;
  }
  const double a = degrees * std::numbers::pi / 180.0;
  c = std::cos(a);
  s = std::sin(a);
}

}  // namespace

Eigen::MatrixXd plane_rotation_matrix(int n, const PlaneRotation& r) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
  double c = 1, s = 0;
  cos_sin_degrees(r.degrees, c, s);
  m(r.i, r.i) = c;
  m(r.j, r.i) = s;
  m(r.i, r.j) = -s;
  m(r.j, r.j) = c;
  return m;
}

Eigen::MatrixXd compose_plane_rotations(int n, const std::vector<PlaneRotation>& rotations) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
  for (const PlaneRotation& r : rotations) m = plane_rotation_matrix(n, r) * m;
  return m;
}

}  // namespace ndr
