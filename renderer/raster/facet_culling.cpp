#include <ndrender/core/error.h>
#include <ndrender/raster/facet_culling.h>

#include <algorithm>
#include <unordered_map>

namespace ndr {

namespace {

// Each face's edges: the mesh edges that join two consecutive corners of it.
PolygonList face_edges(const WireMesh& mesh) {
  std::unordered_map<std::uint64_t, std::uint32_t> edge_of;
  edge_of.reserve(mesh.edges.size() * 2);
  const auto key = [](std::uint32_t u, std::uint32_t v) {
    return (std::uint64_t(std::min(u, v)) << 32) | std::max(u, v);
  };
  for (std::uint32_t e = 0; e < mesh.edges.size(); ++e)
    edge_of.emplace(key(mesh.edges[e][0], mesh.edges[e][1]), e);
  PolygonList out;
  std::vector<std::uint32_t> edges;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto corners = mesh.faces[f];
    edges.clear();
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const auto it = edge_of.find(key(corners[i], corners[(i + 1) % corners.size()]));
      if (it != edge_of.end()) edges.push_back(it->second);
    }
    out.push_back(edges);
  }
  return out;
}

}  // namespace

FacetCulling::FacetCulling(const WireMesh& mesh, int dim) {
  NDR_DCHECK(dim == 3 || dim == 4);
  const Eigen::Index n = mesh.vertices.rows();
  if (dim == 3) {
    for (std::uint32_t f = 0; f < mesh.faces.size(); ++f) facet_faces_.push_back({&f, 1});
  } else {
    facet_faces_ = mesh.cells;
  }
  face_edges_ = face_edges(mesh);
  face_corners_ = mesh.faces;
  const Eigen::VectorXd centre = mesh.vertices.rowwise().mean();
  const std::size_t facets = facet_faces_.size();
  normals_.resize(n, static_cast<Eigen::Index>(facets));
  centroids_.resize(n, static_cast<Eigen::Index>(facets));
  std::vector<std::uint32_t> corners;
  for (std::size_t c = 0; c < facets; ++c) {
    corners.clear();
    for (const std::uint32_t f : facet_faces_[c])
      for (const std::uint32_t v : mesh.faces[f]) corners.push_back(v);
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    Eigen::MatrixXd centred(n, static_cast<Eigen::Index>(corners.size()));
    for (std::size_t i = 0; i < corners.size(); ++i)
      centred.col(static_cast<Eigen::Index>(i)) = mesh.vertices.col(corners[i]);
    const Eigen::VectorXd g = centred.rowwise().mean();
    centred.colwise() -= g;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeFullU);
    Eigen::VectorXd normal = svd.matrixU().col(n - 1);  // singular values are sorted, largest first
    if (normal.dot(g - centre) < 0) normal = -normal;
    normals_.col(static_cast<Eigen::Index>(c)) = normal;
    centroids_.col(static_cast<Eigen::Index>(c)) = g;
  }
  facet_drawn_.assign(facets, 1);
  face_drawn_.assign(mesh.faces.size(), 1);
  edge_drawn_.assign(mesh.edges.size(), 1);
  vertex_drawn_.assign(static_cast<std::size_t>(mesh.vertices.cols()), 1);
}

void FacetCulling::update(const AffineMap& view_from_object, const ProjectionChain& chain) {
  const Eigen::Index n = normals_.rows();
  // Normals map by the inverse transpose; points by the map itself.
  const Eigen::MatrixXd normal_map = view_from_object.linear.inverse().transpose();
  const Eigen::MatrixXd normals = normal_map * normals_;
  Eigen::MatrixXd points = view_from_object.linear * centroids_;
  points.colwise() += view_from_object.offset;
  const bool perspective = chain.kind() == ProjectionKind::kPerspective;
  Eigen::VectorXd eye = Eigen::VectorXd::Zero(n);
  eye[n - 1] = perspective ? -chain.eye_distance(0) : -1.0;
  for (Eigen::Index c = 0; c < normals.cols(); ++c) {
    const double facing =
        perspective ? normals.col(c).dot(eye - points.col(c)) : normals.col(c).dot(eye);
    facet_drawn_[static_cast<std::size_t>(c)] = facing > 0;
  }
  std::fill(face_drawn_.begin(), face_drawn_.end(), 0);
  std::fill(edge_drawn_.begin(), edge_drawn_.end(), 0);
  std::fill(vertex_drawn_.begin(), vertex_drawn_.end(), 0);
  for (std::size_t c = 0; c < facet_drawn_.size(); ++c) {
    if (!facet_drawn_[c]) continue;
    for (const std::uint32_t f : facet_faces_[c]) face_drawn_[f] = 1;
  }
  for (std::size_t f = 0; f < face_drawn_.size(); ++f) {
    if (!face_drawn_[f]) continue;
    for (const std::uint32_t e : face_edges_[f]) edge_drawn_[e] = 1;
    for (const std::uint32_t v : face_corners_[f]) vertex_drawn_[v] = 1;
  }
}

std::size_t FacetCulling::drawn_facets() const {
  return static_cast<std::size_t>(std::count(facet_drawn_.begin(), facet_drawn_.end(), 1));
}

}  // namespace ndr
