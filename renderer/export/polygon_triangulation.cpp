#include <ndrender/export/polygon_triangulation.h>
#include <ndrender/math/eigen_decompositions.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ndr {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

std::vector<Triangle> fan(std::uint32_t k) {
  std::vector<Triangle> out;
  for (std::uint32_t i = 1; i + 1 < k; ++i) out.push_back({0, i, i + 1});
  return out;
}

// p inside or on the triangle abc (counter-clockwise).
bool in_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c, double eps) {
  return cross(b - a, p - a) >= -eps && cross(c - b, p - b) >= -eps && cross(a - c, p - c) >= -eps;
}

}  // namespace

std::vector<Triangle> triangulate_polygon(const Eigen::MatrixXd& corners) {
  const auto k = static_cast<std::uint32_t>(corners.cols());
  if (k < 3) return {};
  if (k == 3) return {{0, 1, 2}};
  const Eigen::VectorXd mean = corners.rowwise().mean();
  const Eigen::MatrixXd centred = corners.colwise() - mean;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
  if (svd.singularValues().size() < 2 || !(svd.singularValues()[1] > 0)) return fan(k);
  const Eigen::MatrixXd plane = svd.matrixU().leftCols(2).transpose() * centred;  // 2×k
  std::vector<Eigen::Vector2d> p(k);
  for (std::uint32_t i = 0; i < k; ++i) p[i] = plane.col(i);

  double area2 = 0;  // twice the signed area
  for (std::uint32_t i = 0; i < k; ++i) area2 += cross(p[i], p[(i + 1) % k]);
  const double scale = svd.singularValues()[0];
  const double eps = 1e-12 * scale * scale;
  if (std::abs(area2) <= eps) return fan(k);
  if (area2 < 0) {
    for (auto& q : p) q.y() = -q.y();  // make the polygon counter-clockwise
  }
  bool convex = true;
  for (std::uint32_t i = 0; i < k && convex; ++i) {
    convex = cross(p[(i + 1) % k] - p[i], p[(i + 2) % k] - p[(i + 1) % k]) >= -eps;
  }
  if (convex) return fan(k);

  std::vector<std::uint32_t> left(k);
  std::iota(left.begin(), left.end(), 0u);
  std::vector<Triangle> out;
  out.reserve(k - 2);
  while (left.size() > 3) {
    const std::size_t m = left.size();
    bool cut = false;
    for (std::size_t i = 0; i < m && !cut; ++i) {
      const std::uint32_t a = left[(i + m - 1) % m], b = left[i], c = left[(i + 1) % m];
      if (cross(p[b] - p[a], p[c] - p[b]) <= eps) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        const std::uint32_t q = left[j];
        // On the ear's border counts as inside: a corner on the cut a–c would be cut off.
        if (q != a && q != b && q != c && in_triangle(p[q], p[a], p[b], p[c], eps)) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
      cut = true;
    }
    if (!cut) {
      // Only for a self-intersecting polygon: no ear left, so fan what remains.
      for (std::size_t i = 1; i + 1 < left.size(); ++i)
        out.push_back({left[0], left[i], left[i + 1]});
      return out;
    }
  }
  out.push_back({left[0], left[1], left[2]});
  return out;
}

}  // namespace ndr
