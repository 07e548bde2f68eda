#include <ndrender/geometry/explicit_mesh.h>
#include <ndrender/geometry/mesh_arrays.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ndr {

namespace {

SourceLocation at(const SourceLocation& where, std::size_t row, std::size_t column) {
  SourceLocation out = where;
  out.json_path += "/" + std::to_string(row) + "/" + std::to_string(column);
  return out;
}

// Index `value` (row `row`, column `column` of its array) as a vertex of a mesh of `count`.
std::uint32_t vertex_index(std::int64_t value, std::size_t count, const SourceLocation& where,
                           std::size_t row, std::size_t column) {
  if (value < 0 || static_cast<std::uint64_t>(value) >= count) {
    throw InputError(at(where, row, column), "vertex index " + std::to_string(value) +
                                                 " is out of range; expected 0 … " +
                                                 std::to_string(count - 1) + " (the shape has " +
                                                 std::to_string(count) + " vertices)");
  }
  return static_cast<std::uint32_t>(value);
}

void check_vertices(const MeshArrays& a, int dim) {
  if (a.vertices.rows() != dim) {
    throw InputError(a.vertices_where, "the vertices have " + std::to_string(a.vertices.rows()) +
                                           " coordinates each; expected " + std::to_string(dim) +
                                           " (the scene's dim), an (N, " + std::to_string(dim) +
                                           ") array");
  }
  for (Eigen::Index v = 0; v < a.vertices.cols(); ++v) {
    for (Eigen::Index k = 0; k < a.vertices.rows(); ++k) {
      if (!std::isfinite(a.vertices(k, v))) {
        throw InputError(
            at(a.vertices_where, static_cast<std::size_t>(v), static_cast<std::size_t>(k)),
            "the coordinate is " + std::to_string(a.vertices(k, v)) + "; expected a finite number");
      }
    }
  }
}

std::vector<Edge> checked_edges(const MeshArrays& a, std::size_t count) {
  const std::vector<std::int64_t>& ends = *a.edges;
  std::vector<Edge> out(ends.size() / 2);
  for (std::size_t e = 0; e < out.size(); ++e) {
    for (std::size_t k = 0; k < 2; ++k)
      out[e][k] = vertex_index(ends[2 * e + k], count, a.edges_where, e, k);
  }
  if (const auto problem = find_edge_problem(out, count)) {
    SourceLocation where = a.edges_where;
    where.json_path += "/" + std::to_string(problem->edge);
    throw InputError(where, problem->message);
  }
  return out;
}

PolygonList checked_faces(const MeshArrays& a, std::size_t count) {
  const std::vector<std::int64_t>& index = *a.faces;
  const auto k = static_cast<std::size_t>(a.face_size);
  PolygonList out;
  out.index.reserve(index.size());
  out.start.reserve(k > 0 ? index.size() / k + 1 : 1);
  std::vector<std::uint32_t> face(k);
  for (std::size_t f = 0; k > 0 && f < index.size() / k; ++f) {
    for (std::size_t j = 0; j < k; ++j) {
      face[j] = vertex_index(index[f * k + j], count, a.faces_where, f, j);
      if (std::find(face.begin(), face.begin() + j, face[j]) != face.begin() + j) {
        throw InputError(at(a.faces_where, f, j),
                         "vertex " + std::to_string(face[j]) +
                             " is repeated in this face; expected each vertex once, in cyclic "
                             "order");
      }
    }
    out.push_back(face);
  }
  return out;
}

}  // namespace

CheckedMeshArrays take_mesh_arrays(MeshArrays& a, int dim) {
  check_vertices(a, dim);
  const auto count = static_cast<std::size_t>(a.vertices.cols());
  CheckedMeshArrays out;
  if (a.edges) out.edges = checked_edges(a, count);
  if (a.faces) out.faces = checked_faces(a, count);
  out.vertices = std::move(a.vertices);
  return out;
}

}  // namespace ndr
