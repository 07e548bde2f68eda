#include <ndrender/math/gaussian_slice.h>
#include <ndrender/projection/drawn_mesh.h>
#include <ndrender/scene/scene_pose.h>

#include <cmath>

namespace ndr {
namespace {

// H(t) in the object's frame: n·(R·p + T) = d  ⇔  (Rᵀn)·p = d − n·T.
Hyperplane object_plane(const Scene& scene, const SceneObject& object, double t) {
  const Hyperplane world = object.slice->path.at(t);
  const Pose pose = object.motion.at(t, scene.dim);
  return {pose.rotation.transpose() * world.normal,
          world.offset - world.normal.dot(pose.translation)};
}

// A Gaussian's section: the template mapped into H (nothing drawn when H misses the ellipsoid).
void gaussian_section(const Scene& scene, const SceneObject& object, double t,
                      const Hyperplane& plane, CoordinateFrame frame, DrawnMesh& out) {
  const ObjectSlice& slice = *object.slice;
  const GaussianFrame at_t = object.gaussian->frame_at(t);
  const Eigen::VectorXd lambda = at_t.axis_lengths.cwiseAbs2();
  const Gaussian g{at_t.mean, at_t.axes * lambda.asDiagonal() * at_t.axes.transpose()};
  const GaussianSlice s = slice_gaussian(g, plane);
  const double k = s.section_sigma(object.gaussian_scale);
  out.view_from_mesh = view_from_pose(scene, object, t, frame);
  if (!(k > 0)) {
    out.section.vertices.resize(scene.dim, 0);
    out.section.edges.clear();
    out.section.faces = PolygonList{};
    out.mesh = &out.section;
    return;
  }
  const GaussianFrame c = principal_frame(s.conditional);
  const Eigen::Index n = scene.dim;
  Eigen::MatrixXd linear = Eigen::MatrixXd::Zero(n, n);  // the template's n-th row is 0
  linear.leftCols(n - 1) = s.basis * c.axes * (k * c.axis_lengths).asDiagonal();
  const Eigen::VectorXd offset = s.origin + s.basis * c.mean;
  AffineMap& map = out.view_from_mesh;
  map.offset += map.linear * offset;
  map.linear = map.linear * linear;
  out.mesh = &slice.gaussian_template;
}

// A slice tour's slab: per point, 1 within `thickness` of the plane anchor + span F, else the
// outside opacity; ‖(I − FFᵀ)u‖² = ‖u‖² − ‖Fᵀu‖² for u = p − anchor (F orthonormal), computed as
// the difference so that a point on the plane is at distance 0 to rounding.
void plane_slab(const Scene& scene, const SceneObject& object, double t, std::vector<float>& fade) {
  const ObjectSlice& slice = *object.slice;
  const Eigen::MatrixXd frame = object_projection_frame(scene, object, t);
  const Eigen::MatrixXd u = object.mesh.vertices.colwise() - slice.anchor;
  const Eigen::VectorXd along = (frame.transpose() * u).colwise().squaredNorm().transpose();
  const Eigen::VectorXd all = u.colwise().squaredNorm().transpose();
  const double h2 = slice.thickness * slice.thickness;
  fade.resize(static_cast<std::size_t>(u.cols()));
  for (Eigen::Index v = 0; v < u.cols(); ++v)
    fade[static_cast<std::size_t>(v)] =
        all[v] - along[v] <= h2 ? 1.0f : static_cast<float>(slice.outside_opacity);
}

}  // namespace

void compute_drawn_mesh(const Scene& scene, const SceneObject& object, double t, DrawnMesh& out,
                        CoordinateFrame frame) {
  out.fade.clear();
  out.sectioned = false;
  out.mesh = &object.mesh;
  if (!object.slice) {
    out.view_from_mesh = view_from_object(scene, object, t, frame);
    return;
  }
  const ObjectSlice& slice = *object.slice;
  if (slice.kind == ObjectSlice::Kind::kPlaneSlab) {
    out.view_from_mesh = view_from_object(scene, object, t, frame);
    plane_slab(scene, object, t, out.fade);
    return;
  }
  const Hyperplane plane = object_plane(scene, object, t);
  if (slice.kind == ObjectSlice::Kind::kGaussian) {
    out.sectioned = true;
    gaussian_section(scene, object, t, plane, frame, out);
    return;
  }
  out.view_from_mesh = view_from_object(scene, object, t, frame);
  if (slice.kind == ObjectSlice::Kind::kSlab) {
    // A point set: the slab |u·p − d| ≤ thickness.
    const Eigen::VectorXd s = object.mesh.vertices.transpose() * plane.normal -
                              Eigen::VectorXd::Constant(object.mesh.vertices.cols(), plane.offset);
    out.fade.resize(static_cast<std::size_t>(s.size()));
    for (Eigen::Index v = 0; v < s.size(); ++v) {
      const double inside = 1 - std::abs(s[v]) / slice.thickness;
      out.fade[static_cast<std::size_t>(v)] =
          inside < 0 ? 0.0f : (slice.fade ? static_cast<float>(inside) : 1.0f);
    }
    return;
  }
  out.sectioned = true;
  polytope_section(object.mesh, slice.tables, plane.normal, plane.offset, out.scratch, out.section);
  out.mesh = &out.section;
}

DrawnCapacity drawn_capacity(const SceneObject& object) {
  const WireMesh& mesh = object.mesh;
  if (!object.slice) return {mesh.edges.size(), static_cast<std::size_t>(mesh.vertices.cols())};
  const ObjectSlice& slice = *object.slice;
  if (slice.kind == ObjectSlice::Kind::kGaussian)
    return {slice.gaussian_template.edges.size(),
            static_cast<std::size_t>(slice.gaussian_template.vertices.cols())};
  if (slice.kind == ObjectSlice::Kind::kSlab || slice.kind == ObjectSlice::Kind::kPlaneSlab)
    return {mesh.edges.size(), static_cast<std::size_t>(mesh.vertices.cols())};
  return {slice.tables.most_edges(), slice.tables.most_vertices(mesh)};
}

}  // namespace ndr
