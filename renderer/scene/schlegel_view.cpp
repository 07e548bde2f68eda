#include <ndrender/core/number_text.h>
#include <ndrender/geometry/polytope_facets.h>
#include <ndrender/math/orthonormal_complement.h>
#include <ndrender/scene/faces_and_cells.h>
#include <ndrender/scene/object_faces.h>
#include <ndrender/scene/scene_value_check.h>
#include <ndrender/scene/schlegel_view.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ndr {
namespace {

// The most facets the eye rule looks through (a 20-orthoplex has 2²⁰).
constexpr double kMaxSchlegelFacets = 1 << 20;

int schlegel_object(const SchlegelDescription& sd, const Scene& scene) {
  if (!sd.object) return 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name == sd.object->value) return static_cast<int>(i);
  std::vector<std::string> names;
  for (const SceneObject& o : scene.objects)
    names.push_back(std::string(1, '\'') + printable(o.name) + '\'');
  fail(sd.object->where, "no object is named '" + printable(sd.object->value) +
                             "'; expected one of " + join_names(names, ", "));
}

struct WorldFacet {
  Eigen::VectorXd normal;
  double offset = 0;
};

WorldFacet in_world(const Facet& f, const Pose& pose) {
  const Eigen::VectorXd u = pose.rotation * f.normal;
  return {u, f.offset + u.dot(pose.translation)};
}

}  // namespace

void build_schlegel_view(BuildState& state, const CameraDescription& cd, Scene& scene) {
  if (!cd.schlegel) return;
  const SchlegelDescription& sd = *cd.schlegel;
  const int n = state.dim;
  if (scene.camera.kind != ProjectionKind::kPerspective || n < 3)
    fail(sd.where,
         "a Schlegel diagram is a perspective view from just outside a facet; expected "
         "\"projection\": \"perspective\" and dim ≥ 3");
  const int index = schlegel_object(sd, scene);
  SceneObject& o = scene.objects[static_cast<std::size_t>(index)];
  if (draws_cells(state.description.objects[static_cast<std::size_t>(index)].style))
    fail(sd.where, "object '" + printable(o.name) +
                       "' draws shrunk cells, which are not its facets; expected a Schlegel view "
                       "of an object without cell keys");
  if (o.faced_shape == FacedShape::kCell24 || o.faced_shape == FacedShape::kCell120 ||
      o.faced_shape == FacedShape::kCell600) {
    try {
      ensure_faces(o, true, state.description.file, state.total_faces);
    } catch (const InputError& e) {
      throw e.relocated(sd.where);
    }
  }
  const double count = facet_count(o.faced_shape, o.mesh);
  if (count == 0)
    fail(sd.where, "object '" + printable(o.name) +
                       "' has no known facets; expected a polytope (hypercube, simplex, "
                       "cross-polytope, 24-, 120- or 600-cell) or a 4-D OFF file with cells");
  if (count > kMaxSchlegelFacets)
    fail(sd.where, "object '" + printable(o.name) + "' has " + format_count(count) +
                       " facets; expected at most " + format_count(kMaxSchlegelFacets) +
                       ", which the eye's placement looks through");
  const auto k = static_cast<std::size_t>(integer_in(
      sd.facet, 0, static_cast<long long>(count) - 1,
      "a facet 0 … " + format_count(count - 1) + " of object '" + printable(o.name) + "'"));

  const Pose pose = o.motion.at(0, n);
  const Facet facet = polytope_facet(o.faced_shape, o.mesh, k);
  const WorldFacet chosen = in_world(facet, pose);
  const Eigen::VectorXd& u = chosen.normal;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  for (const std::uint32_t v : facet.vertices) c += o.mesh.vertices.col(v);
  c = pose.rotation * (c / static_cast<double>(facet.vertices.size())) + pose.translation;
  const Eigen::VectorXd g = pose.rotation * o.mesh.vertices.rowwise().mean() + pose.translation;
  const double a = u.dot(c - g);
  double eps_max = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < static_cast<std::size_t>(count); ++j) {
    if (j == k) continue;
    const WorldFacet other = in_world(polytope_facet(o.faced_shape, o.mesh, j), pose);
    const double along = other.normal.dot(u);
    if (along > 1e-12) eps_max = std::min(eps_max, (other.offset - other.normal.dot(c)) / along);
  }
  const double eps = std::min(a, 0.5 * eps_max);
  double rho = 0;
  for (const std::uint32_t v : facet.vertices)
    rho = std::max(rho, (pose.rotation * o.mesh.vertices.col(v) + pose.translation - c).norm());
  if (!(a > 0) || !(eps > 0) || !(rho > 0))
    fail(sd.where, "facet " + std::to_string(k) + " of object '" + printable(o.name) +
                       "' does not bound it (its height above the centroid is " +
                       number_text(a, 6) + "); expected a convex polytope");

  SchlegelView view;
  view.object = index;
  view.facet = k;
  view.facet_vertices = facet.vertices;
  view.base.rotation = Eigen::MatrixXd(n, n);
  view.base.rotation << orthonormal_complement(-u, true), -u;
  view.base.translation = c - a * u;
  scene.camera.schlegel = std::move(view);
  scene.camera.steps.resize(static_cast<std::size_t>(n - 2), scene.camera.steps.front());
  scene.camera.steps[0] = {eps / rho, a + eps};
}

}  // namespace ndr
