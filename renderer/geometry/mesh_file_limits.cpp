#include <ndrender/core/number_text.h>
#include <ndrender/geometry/mesh_file_limits.h>
#include <ndrender/geometry/mesh_limits.h>

namespace ndr {
namespace {

void check_at_most(double count, double limit, const std::string& noun, const std::string& kind,
                   const SourceLocation& where) {
  if (count > limit)
    throw InputError(where, "the file has " + format_count(count) + " " + noun +
                                "; expected at most " + format_count(limit) + ", the renderer's " +
                                kind + " limit");
}

}  // namespace

void check_declared_vertices(unsigned long long count, int dim, const std::string& noun,
                             const SourceLocation& where) {
  const double vertices = static_cast<double>(count);
  check_at_most(vertices, kMaxVertices, noun, "vertex", where);
  const double bytes = estimated_bytes(MeshSize{vertices, 0}, dim);
  if (bytes > kMaxSceneBytes)
    throw InputError(where, format_count(vertices) + " " + noun + " in " + std::to_string(dim) +
                                "-D take " + format_bytes(bytes) + "; expected at most " +
                                format_bytes(kMaxSceneBytes) + ", the scene's memory limit");
}

void check_declared_edges(unsigned long long count, const std::string& noun,
                          const SourceLocation& where) {
  check_at_most(static_cast<double>(count), kMaxEdges, noun, "edge", where);
}

}  // namespace ndr
