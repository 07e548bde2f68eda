#include <ndrender/core/error.h>
#include <ndrender/geometry/polytope_facets.h>

#include <algorithm>
#include <cmath>

namespace ndr {
namespace {

bool uses_cells(FacedShape shape, const WireMesh& mesh) {
  const bool family = shape == FacedShape::kHypercube || shape == FacedShape::kSimplex ||
                      shape == FacedShape::kCrossPolytope;
  return !family && mesh.vertices.rows() == 4 && !mesh.cells.empty();
}

Eigen::VectorXd centroid(const WireMesh& mesh, const std::vector<std::uint32_t>& vertices) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(mesh.vertices.rows());
  for (const std::uint32_t v : vertices) c += mesh.vertices.col(v);
  return c / static_cast<double>(vertices.size());
}

// u ⟂ the facet's affine span, away from the centroid of every vertex: the span's directions
// v − c orthonormalised (Gram–Schmidt, two passes) until n − 1 are found, then the unit vector
// e_i with the largest remainder orthogonal to them.
Eigen::VectorXd span_normal(const WireMesh& mesh, const std::vector<std::uint32_t>& vertices) {
  const Eigen::VectorXd c = centroid(mesh, vertices);
  const Eigen::Index n = mesh.vertices.rows();
  std::vector<Eigen::VectorXd> basis;
  const auto remainder = [&](Eigen::VectorXd v) {
    for (int pass = 0; pass < 2; ++pass)
      for (const Eigen::VectorXd& b : basis) v -= b.dot(v) * b;
    return v;
  };
  double scale = 0;
  for (const std::uint32_t v : vertices) scale = std::max(scale, (mesh.vertices.col(v) - c).norm());
  for (const std::uint32_t v : vertices) {
    if (static_cast<Eigen::Index>(basis.size()) == n - 1) break;
    const Eigen::VectorXd r = remainder(mesh.vertices.col(v) - c);
    if (r.norm() > 1e-6 * scale) basis.push_back(r.normalized());
  }
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::VectorXd r = remainder(Eigen::VectorXd::Unit(n, i));
    if (r.norm() > u.norm()) u = r;
  }
  u.normalize();
  const Eigen::VectorXd g = mesh.vertices.rowwise().mean();
  if (u.dot(c - g) < 0) u = -u;
  return u;
}

}  // namespace

double facet_count(FacedShape shape, const WireMesh& mesh) {
  const int n = static_cast<int>(mesh.vertices.rows());
  switch (shape) {
    case FacedShape::kHypercube:
      return 2.0 * n;
    case FacedShape::kSimplex:
      return n + 1.0;
    case FacedShape::kCrossPolytope:
      return std::ldexp(1.0, n);
    default:
      return uses_cells(shape, mesh) ? static_cast<double>(mesh.cells.size()) : 0.0;
  }
}

Facet polytope_facet(FacedShape shape, const WireMesh& mesh, std::size_t k) {
  NDR_DCHECK(static_cast<double>(k) < facet_count(shape, mesh));
  const Eigen::Index n = mesh.vertices.rows();
  const std::size_t count = static_cast<std::size_t>(mesh.vertices.cols());
  Facet f;
  switch (shape) {
    case FacedShape::kHypercube: {
      const std::size_t axis = k / 2;
      const bool positive = k % 2 == 0;
      for (std::size_t v = 0; v < count; ++v)
        if (((v >> axis) & 1) == (positive ? 1u : 0u))
          f.vertices.push_back(static_cast<std::uint32_t>(v));
      f.normal =
          (positive ? 1.0 : -1.0) * Eigen::VectorXd::Unit(n, static_cast<Eigen::Index>(axis));
      break;
    }
    case FacedShape::kSimplex: {
      for (std::size_t v = 0; v < count; ++v)
        if (v != k) f.vertices.push_back(static_cast<std::uint32_t>(v));
      const Eigen::VectorXd g = mesh.vertices.rowwise().mean();
      f.normal = (g - mesh.vertices.col(static_cast<Eigen::Index>(k))).normalized();
      break;
    }
    case FacedShape::kCrossPolytope: {
      f.normal = Eigen::VectorXd(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        const bool positive = ((k >> i) & 1) != 0;
        f.vertices.push_back(static_cast<std::uint32_t>(2 * i + (positive ? 0 : 1)));
        f.normal[i] = positive ? 1.0 : -1.0;
      }
      f.normal /= std::sqrt(static_cast<double>(n));
      break;
    }
    default: {
      for (const std::uint32_t face : mesh.cells[k])
        for (const std::uint32_t v : mesh.faces[face]) f.vertices.push_back(v);
      std::sort(f.vertices.begin(), f.vertices.end());
      f.vertices.erase(std::unique(f.vertices.begin(), f.vertices.end()), f.vertices.end());
      f.normal = span_normal(mesh, f.vertices);
      break;
    }
  }
  std::sort(f.vertices.begin(), f.vertices.end());
  f.offset = 0;
  for (const std::uint32_t v : f.vertices) f.offset += f.normal.dot(mesh.vertices.col(v));
  f.offset /= static_cast<double>(f.vertices.size());
  return f;
}

}  // namespace ndr
