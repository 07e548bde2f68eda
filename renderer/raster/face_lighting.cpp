#include <ndrender/raster/face_lighting.h>

#include <cmath>
#include <limits>
#include <span>

namespace ndr {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool visible(const Eigen::Vector3d& p) { return !std::isnan(p.x()); }

// Newell's vector area (twice the area, along the normal) of the visible corners, and their mean;
// false when fewer than three are visible or the area is 0.
bool vector_area(std::span<const std::uint32_t> corners, const std::vector<Eigen::Vector3d>& p,
                 Eigen::Vector3d& area, Eigen::Vector3d& mean) {
  area.setZero();
  mean.setZero();
  int count = 0;
  const Eigen::Vector3d* first = nullptr;
  const Eigen::Vector3d* previous = nullptr;
  const auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    area.x() += (a.y() - b.y()) * (a.z() + b.z());
    area.y() += (a.z() - b.z()) * (a.x() + b.x());
    area.z() += (a.x() - b.x()) * (a.y() + b.y());
  };
  for (const std::uint32_t v : corners) {
    if (!visible(p[v])) continue;
    if (previous) add(*previous, p[v]);
    if (!first) first = &p[v];
    previous = &p[v];
    mean += p[v];
    ++count;
  }
  if (count < 3) return false;
  add(*previous, *first);
  mean /= count;
  return area.squaredNorm() > 0;
}

}  // namespace

void shade_faces(const WireMesh& mesh, const AffineMap& view_from_object,
                 const ProjectionChain& chain, bool smooth, FaceShades& out,
                 std::vector<Eigen::Vector3d>& scratch) {
  const std::size_t faces = mesh.faces.size();
  out.flat.assign(faces, 1.0f);
  out.corners.clear();
  if (smooth) out.corners.assign(mesh.faces.index.size(), 1.0f);
  const Eigen::Index n = mesh.vertices.rows();
  if (n < 3) {  // every face lies in the picture, facing the viewer
    const float shade = lambert_shade(Eigen::Vector3d(0, 0, -1));
    out.flat.assign(faces, shade);
    if (smooth) out.corners.assign(mesh.faces.index.size(), shade);
    return;
  }
  // The vertices' 3-D images (NaN: behind an eye before 3-D).
  const std::size_t count = static_cast<std::size_t>(mesh.vertices.cols());
  scratch.resize(count);
  Eigen::VectorXd y(n);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::size_t seen = 0;
  for (std::size_t v = 0; v < count; ++v) {
    y.noalias() = view_from_object.linear * mesh.vertices.col(static_cast<Eigen::Index>(v)) +
                  view_from_object.offset;
    scratch[v] = Eigen::Vector3d(kNaN, kNaN, kNaN);
    if (n == 3) {
      scratch[v] = y;
    } else if (const auto p = chain.project_to_3d_in_place(std::span<double>(y.data(), n))) {
      scratch[v] = p->view3;
    }
    if (visible(scratch[v])) centre += scratch[v], ++seen;
  }
  if (seen > 0) centre /= static_cast<double>(seen);
  const int last = chain.step_count() - 1;
  const bool perspective = chain.kind() == ProjectionKind::kPerspective;
  const Eigen::Vector3d eye(0, 0, -chain.eye_distance(last));
  // Per face: its vector area, whether it turns towards the viewer (+1) or away (−1), and
  // whether it points outward (+1) or inward (−1).
  std::vector<Eigen::Vector3d> areas(faces, Eigen::Vector3d::Zero());
  std::vector<signed char> viewer(faces, 0), outward(faces, 1);
  std::vector<Eigen::Vector3d> vertex_normals(smooth ? count : 0, Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < faces; ++f) {
    Eigen::Vector3d area, mean;
    if (!vector_area(mesh.faces[f], scratch, area, mean)) continue;
    const double facing = perspective ? area.dot(eye - mean) : -area.z();
    viewer[f] = facing >= 0 ? 1 : -1;
    areas[f] = area;
    out.flat[f] = lambert_shade(viewer[f] * area.normalized());
    if (!smooth) continue;
    outward[f] = area.dot(mean - centre) >= 0 ? 1 : -1;
    for (const std::uint32_t v : mesh.faces[f]) vertex_normals[v] += outward[f] * area;
  }
  if (!smooth) return;
  for (std::size_t f = 0; f < faces; ++f) {
    if (viewer[f] == 0) continue;
    const auto corners = mesh.faces[f];
    float sum = 0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector3d& vn = vertex_normals[corners[i]];
      const Eigen::Vector3d normal = vn.squaredNorm() > 0
                                         ? Eigen::Vector3d(viewer[f] * outward[f] * vn.normalized())
                                         : Eigen::Vector3d(viewer[f] * areas[f].normalized());
      const float shade = lambert_shade(normal);
      out.corners[mesh.faces.start[f] + i] = shade;
      sum += shade;
    }
    out.flat[f] = sum / static_cast<float>(corners.size());
  }
}

}  // namespace ndr
