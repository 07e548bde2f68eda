#include <ndrender/export/face_drawing.h>

#include <cstring>
#include <map>
#include <utility>

namespace ndr {

bool draws_faces(const SceneObject& o) { return o.style.face_opacity > 0 && !o.mesh.faces.empty(); }

std::size_t face_drawing_points(const SceneObject& o) {
  if (!draws_faces(o)) return 0;
  if (o.face_colors.empty()) return static_cast<std::size_t>(o.mesh.vertices.cols());
  return o.mesh.faces.index.size();
}

FaceDrawing face_drawing(const SceneObject& o) {
  FaceDrawing d;
  if (!draws_faces(o)) return d;
  const WireMesh& m = o.mesh;
  d.opacity = o.style.face_opacity;
  const bool per_face = !o.face_colors.empty();
  std::vector<std::uint32_t> point_of;  // per face corner, in faces.index order
  if (!per_face) {
    d.points = m.vertices;
    d.colors.assign(static_cast<std::size_t>(m.vertices.cols()), o.style.face_color);
    point_of = m.faces.index;
  } else {
    // One point per (vertex, colour): the colour's bits tell colours apart exactly.
    std::map<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>, std::uint32_t> copy;
    std::vector<std::uint32_t> source;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
      const LinearRgb& c = o.face_colors[f];
      std::array<std::uint32_t, 3> bits{};
      std::memcpy(bits.data(), &c.r, 4);
      std::memcpy(bits.data() + 1, &c.g, 4);
      std::memcpy(bits.data() + 2, &c.b, 4);
      for (std::uint32_t v : m.faces[f]) {
        const auto [it, added] =
            copy.emplace(std::make_pair(v, bits), static_cast<std::uint32_t>(source.size()));
        if (added) {
          source.push_back(v);
          d.colors.push_back(c);
        }
        point_of.push_back(it->second);
      }
    }
    d.points.resize(m.vertices.rows(), static_cast<Eigen::Index>(source.size()));
    for (std::size_t j = 0; j < source.size(); ++j)
      d.points.col(static_cast<Eigen::Index>(j)) = m.vertices.col(source[j]);
  }
  Eigen::MatrixXd corners;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const std::uint32_t begin = m.faces.start[f], k = m.faces.start[f + 1] - begin;
    corners.resize(m.vertices.rows(), k);
    for (std::uint32_t i = 0; i < k; ++i) corners.col(i) = d.points.col(point_of[begin + i]);
    for (const Triangle& t : triangulate_polygon(corners))
      d.triangles.push_back(
          {point_of[begin + t[0]], point_of[begin + t[1]], point_of[begin + t[2]]});
    ++d.polygons;
  }
  return d;
}

}  // namespace ndr
