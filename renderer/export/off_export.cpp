#include <ndrender/core/atomic_file.h>
#include <ndrender/export/off_export.h>
#include <ndrender/geometry/off_reader.h>
#include <ndrender/projection/drawn_mesh.h>
#include <ndrender/scene/object_faces.h>

namespace ndr {

WireMesh posed_geometry(const Scene& scene, int object, int frame) {
  SceneObject o = scene.objects[static_cast<std::size_t>(object)];
  if (!o.slice) ensure_faces(o, true, scene.source_path);
  DrawnMesh drawn;
  compute_drawn_mesh(scene, o, frame, drawn, CoordinateFrame::kWorld);
  const WireMesh& mesh = *drawn.mesh;
  WireMesh out;
  // A point set keeps the points within its slab, renumbered (a slice tour's are at fade 1, the
  // others at its outside opacity < 1).
  const float inside = o.slice && o.slice->kind == ObjectSlice::Kind::kPlaneSlab ? 1.0f : 0.0f;
  std::vector<Eigen::Index> kept;
  for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
    if (drawn.fade.empty() || (drawn.fade[static_cast<std::size_t>(v)] > 0 &&
                               drawn.fade[static_cast<std::size_t>(v)] >= inside))
      kept.push_back(v);
  out.vertices.resize(mesh.vertices.rows(), static_cast<Eigen::Index>(kept.size()));
  const AffineMap& map = drawn.view_from_mesh;
  for (std::size_t i = 0; i < kept.size(); ++i)
    out.vertices.col(static_cast<Eigen::Index>(i)) =
        map.linear * mesh.vertices.col(kept[i]) + map.offset;
  if (drawn.fade.empty()) {
    out.edges = mesh.edges;
    out.faces = mesh.faces;
    out.cells = mesh.cells;
  }
  return out;
}

void export_off(const Scene& scene, int object, int frame, const std::filesystem::path& file) {
  OffPolytope polytope;
  polytope.mesh = posed_geometry(scene, object, frame);
  AtomicFile out(file);
  out.write(format_off(polytope));
  out.commit();
}

}  // namespace ndr
