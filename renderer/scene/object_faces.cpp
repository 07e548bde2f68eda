#include <ndrender/core/error.h>
#include <ndrender/scene/object_faces.h>
#include <ndrender/scene/scene_limits.h>

namespace ndr {

void ensure_faces(SceneObject& o, bool cells, const std::string& scene_file, double faces_so_far) {
  if (o.faced_shape == FacedShape::kNone) return;
  const bool need_faces = o.mesh.faces.empty();
  const bool need_cells = cells && o.mesh.cells.empty();
  if (!need_faces && !need_cells) return;
  const int n = static_cast<int>(o.mesh.vertices.rows());
  const FaceSize size = face_size(o.faced_shape, n);
  if (size.faces == 0) return;
  const double mesh_bytes = estimated_bytes(
      {static_cast<double>(o.mesh.vertices.cols()), static_cast<double>(o.mesh.edges.size())}, n);
  const std::string problem =
      face_size_problem(drawn_polygons(size, true, cells), faces_so_far, mesh_bytes);
  if (!problem.empty())
    throw InputError(SourceLocation{scene_file, 0, 0, {}},
                     "object '" + printable(o.name) + "' has " + problem +
                         "; expected a smaller shape, or no faces");
  build_polytope_faces(o.mesh, o.faced_shape, cells || !o.mesh.cells.empty());
}

void ensure_faces(Scene& scene, bool cells) {
  double so_far = 0;
  for (SceneObject& o : scene.objects) {
    ensure_faces(o, cells, scene.source_path, so_far);
    so_far += drawn_polygons(o.mesh).polygons;
  }
}

}  // namespace ndr
