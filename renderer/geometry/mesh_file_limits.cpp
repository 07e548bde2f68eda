#include "geometry/mesh_file_limits.h"

#include "scene/scene_limits.h"

namespace ndr {

void check_declared_vertices(unsigned long long count, int dim, const std::string& noun,
                             const SourceLocation& where) {
  const double vertices = static_cast<double>(count);
  if (vertices > kMaxVertices)
    throw InputError(where, "the file has " + format_count(vertices) + " " + noun +
                                "; expected at most " + format_count(kMaxVertices) +
                                ", the renderer's vertex limit");
  const double bytes = estimated_bytes(MeshSize{vertices, 0}, dim);
  if (bytes > kMaxSceneBytes)
    throw InputError(where, format_count(vertices) + " " + noun + " in " + std::to_string(dim) +
                                "-D take " + format_bytes(bytes) + "; expected at most " +
                                format_bytes(kMaxSceneBytes) + ", the scene's memory limit");
}

void check_declared_edges(unsigned long long count, const std::string& noun,
                          const SourceLocation& where) {
  const double edges = static_cast<double>(count);
  if (edges > kMaxEdges)
    throw InputError(where, "the file has " + format_count(edges) + " " + noun +
                                "; expected at most " + format_count(kMaxEdges) +
                                ", the renderer's edge limit");
}

}  // namespace ndr
