#include <ndrender/geometry/cross_polytope.h>
#include <ndrender/geometry/gaussian_ellipsoid_template.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/simplex.h>
#include <ndrender/scene/scene_key_table.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_size_check.h>

namespace ndr {

bool fits(const MeshSize& size, int n) {
  return size.edges <= kMaxEdges && size.vertices <= kMaxVertices &&
         estimated_bytes(size, n) <= kMaxSceneBytes;
}

void check_size(const MeshSize& size, int n, const SourceLocation& where, const std::string& what,
                const std::string& hint) {
  if (fits(size, n)) return;
  throw InputError(where, what + " " + format_count(size.vertices) + " vertices and " +
                              format_count(size.edges) + " edges (about " +
                              format_bytes(estimated_bytes(size, n)) +
                              " to render); the limit is " + format_count(kMaxEdges) + " edges, " +
                              format_count(kMaxVertices) + " vertices and about " +
                              format_bytes(kMaxSceneBytes) +
                              " for the whole scene; expected a smaller shape" + hint);
}

void check_generated_size(const BuildState& state, const MeshSize& size,
                          const ShapeDescription& shape, const std::string& label) {
  const int n = state.dim;
  std::string hint;
  if (shape.type.value == ShapeType::kHypercube && !fits(size, n)) {
    int largest = 1;
    while (largest < kMaxHypercubeDim && fits(hypercube_size(largest + 1), largest + 1)) ++largest;
    hint = " (the " + std::to_string(largest) + "-cube is the largest that fits)";
  }
  check_size(size, n, shape.where, label + " has", hint);
  check_size({state.total.vertices + size.vertices, state.total.edges + size.edges}, n, shape.where,
             "with this shape, the objects so far have");
}

void check_predicted_sizes(const BuildState& state) {
  const int n = state.dim;
  const SceneKey& segments = scene_key::kSegments;
  MeshSize total;
  for (const ObjectDescription& o : state.description.objects) {
    const ShapeType type = o.shape.type.value;
    MeshSize size;
    if (const auto polytope = polytope_size(type, n))
      size = *polytope;
    else if (type == ShapeType::kGaussian &&
             (!o.shape.segments || segments.admits(static_cast<double>(o.shape.segments->value))))
      size = gaussian_ellipsoid_template_size(n, o.shape.segments
                                                     ? static_cast<int>(o.shape.segments->value)
                                                     : segments.fallback<int>());
    else
      continue;  // files are checked once read; the 4-D polytopes and meshes are small
    if (!fits(size, n)) continue;  // reported with the shape's own message when it is built
    total.vertices += size.vertices;
    total.edges += size.edges;
    check_size(total, n, o.shape.where, "with this shape, the objects so far have");
  }
}

std::optional<MeshSize> polytope_size(ShapeType type, int n) {
  switch (type) {
    case ShapeType::kHypercube:
      return hypercube_size(n);
    case ShapeType::kSimplex:
      return simplex_size(n);
    case ShapeType::kCrossPolytope:
      return cross_polytope_size(n);
    default:
      return std::nullopt;
  }
}

}  // namespace ndr
