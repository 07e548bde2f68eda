#include <ndrender/core/error.h>
#include <ndrender/geometry/shrunk_cells.h>

#include <algorithm>
#include <map>

namespace ndr {

ShrunkCells shrink_cells(const WireMesh& mesh, std::span<const std::uint32_t> cells,
                         double shrink) {
  NDR_DCHECK(shrink >= 0 && shrink < 1);
  const Eigen::Index n = mesh.vertices.rows();
  ShrunkCells out;
  std::vector<std::uint32_t> local;  // the cell's distinct vertices, in order of first use
  std::map<std::uint32_t, std::uint32_t> copy_of;
  std::vector<Eigen::VectorXd> points;
  std::vector<std::uint32_t> face;
  for (const std::uint32_t c : cells) {
    NDR_DCHECK(c < mesh.cells.size());
    local.clear();
    copy_of.clear();
    const std::uint32_t first = static_cast<std::uint32_t>(points.size());
    for (const std::uint32_t f : mesh.cells[c])
      for (const std::uint32_t v : mesh.faces[f])
        if (copy_of.emplace(v, first + static_cast<std::uint32_t>(local.size())).second)
          local.push_back(v);
    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(n);
    for (const std::uint32_t v : local) centroid += mesh.vertices.col(v);
    centroid /= std::max<double>(1, static_cast<double>(local.size()));
    for (const std::uint32_t v : local)
      points.push_back(centroid + (1 - shrink) * (mesh.vertices.col(v) - centroid));
    std::vector<std::uint32_t> cell_faces;
    std::map<std::pair<std::uint32_t, std::uint32_t>, bool> sides;
    for (const std::uint32_t f : mesh.cells[c]) {
      face.clear();
      for (const std::uint32_t v : mesh.faces[f]) face.push_back(copy_of.at(v));
      for (std::size_t i = 0; i < face.size(); ++i) {
        const auto side = std::minmax(face[i], face[(i + 1) % face.size()]);
        if (side.first != side.second && sides.emplace(side, true).second)
          out.mesh.edges.push_back({face[i], face[(i + 1) % face.size()]});
      }
      cell_faces.push_back(static_cast<std::uint32_t>(out.mesh.faces.size()));
      out.mesh.faces.push_back(face);
      out.face_cell.push_back(c);
    }
    out.mesh.cells.push_back(cell_faces);
  }
  out.mesh.vertices.resize(n, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    out.mesh.vertices.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

}  // namespace ndr
