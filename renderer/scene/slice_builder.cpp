#include <ndrender/core/json_reader.h>
#include <ndrender/geometry/gaussian_ellipsoid_template.h>
#include <ndrender/scene/faces_and_cells.h>
#include <ndrender/scene/motion_builder.h>
#include <ndrender/scene/object_faces.h>
#include <ndrender/scene/pose_path_builder.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_value_check.h>
#include <ndrender/scene/slice_builder.h>

#include <cmath>

namespace ndr {
namespace {

Eigen::VectorXd unit_normal(const NumberList& list, int n) {
  const Eigen::VectorXd v = dim_vector(list, n, "the hyperplane's normal");
  const double length = v.norm();
  if (!(length > 0) || !std::isfinite(length))
    fail(list.where, JsonDocument::value_name(list.where) +
                         " has no direction; expected a non-zero normal of finite length");
  return v / length;
}

HyperplanePath slice_path(BuildState& state, const SliceDescription& sd,
                          const std::optional<EaseDescription>& object_ease) {
  const int n = state.dim;
  Hyperplane plane{Eigen::VectorXd::Unit(n, n - 1),
                   value_or<double>(sd.offset, scene_key::kSliceOffset)};
  if (sd.normal) plane.normal = unit_normal(*sd.normal, n);
  if (!sd.keys) return HyperplanePath({HyperplaneKey{0.0, plane, {}}});
  if (sd.keys->empty()) fail(sd.keys_where, "\"keys\" is empty; expected at least one slice key");
  const std::optional<EaseDescription>& fallback = sd.ease ? sd.ease : object_ease;
  std::vector<HyperplaneKey> keys;
  const SliceKeyDescription* previous = nullptr;
  for (const SliceKeyDescription& k : *sd.keys) {
    if (previous) check_increasing(k.frame, previous->frame);
    const Eigen::VectorXd before = plane.normal;
    if (k.normal) plane.normal = unit_normal(*k.normal, n);
    if (k.offset) plane.offset = checked(*k.offset, scene_key::kSliceKeyOffset);
    if (previous && 1 + before.dot(plane.normal) <= kOppositeNormals)
      fail(k.normal->where,
           "this normal is opposite the previous key's, so no turn leads from one to the other; "
           "expected a key in between, or the same hyperplane written the other way round "
           "(the normal and the offset negated)");
    keys.push_back({k.frame.value, plane, easing_or(k.ease, fallback)});
    state.note_frame(k.frame);
    previous = &k;
  }
  return HyperplanePath(std::move(keys));
}

[[noreturn]] void not_with(const SourceLocation& where, const std::string& what) {
  fail(where, "a sliced object draws its section, not its own vertices, so it takes no " + what +
                  "; expected the slice on a second object");
}

// A slice tour's slab about the projection plane: points only, and not with a hyperplane cut.
ObjectSlice tour_slice(const TourSliceDescription& ts, const ObjectDescription& od,
                       const SceneObject& o, int n) {
  if (od.shape.type.value != ShapeType::kPoints)
    fail(ts.where,
         "a slice tour draws the points near the projection plane; expected a "
         "\"points\" shape, not a " +
             to_string(od.shape.type.value));
  if (od.slice)
    fail(od.slice->where,
         "this object's tour already has a \"slice\" (the slab about the "
         "projection plane); expected one slice, the tour's or this one");
  ObjectSlice slice;
  slice.kind = ObjectSlice::Kind::kPlaneSlab;
  slice.thickness = checked(ts.half_width, scene_key::kTourSliceHalfWidth);
  slice.outside_opacity = value_or<double>(ts.outside_opacity, scene_key::kTourSliceOutsideOpacity);
  slice.anchor = ts.anchor                    ? dim_vector(*ts.anchor, n, "the slab's centre")
                 : o.mesh.vertices.cols() > 0 ? Eigen::VectorXd(o.mesh.vertices.rowwise().mean())
                                              : Eigen::VectorXd::Zero(n);
  return slice;
}

}  // namespace

std::optional<ObjectSlice> object_slice(BuildState& state, const ObjectDescription& od,
                                        SceneObject& o) {
  if (od.tour && od.tour->slice) return tour_slice(*od.tour->slice, od, o, state.dim);
  if (!od.slice) return std::nullopt;
  const SliceDescription& sd = *od.slice;
  const ShapeType type = od.shape.type.value;
  if (draws_cells(od.style)) not_with(sd.where, "cell keys (cell_colors, cell_shrink, cells)");
  if (!od.labels.empty()) not_with(od.labels_where, "labels");
  if (type != ShapeType::kPoints && (sd.thickness || sd.fade))
    fail(sd.thickness ? sd.thickness->where : sd.fade->where,
         "\"thickness\" and \"fade\" are for point sets, whose slab of points near the hyperplane "
         "is drawn; expected neither on a " +
             to_string(type) + ", which is cut exactly");
  ObjectSlice slice;
  slice.path = slice_path(state, sd, od.ease);
  slice.thickness = value_or<double>(sd.thickness, scene_key::kSliceThickness);
  slice.fade = value_or(sd.fade, scene_key::kSliceFade);
  slice.kind = type == ShapeType::kGaussian ? ObjectSlice::Kind::kGaussian
               : type == ShapeType::kPoints ? ObjectSlice::Kind::kSlab
                                            : ObjectSlice::Kind::kSection;
  if (type == ShapeType::kGaussian) {
    const int segments = value_or<int>(od.shape.segments, scene_key::kSegments);
    const WireMesh t = make_gaussian_ellipsoid_template(state.dim - 1, segments);
    slice.gaussian_template.edges = t.edges;
    slice.gaussian_template.vertices = Eigen::MatrixXd::Zero(state.dim, t.vertices.cols());
    slice.gaussian_template.vertices.topRows(state.dim - 1) = t.vertices;
  } else if (type != ShapeType::kPoints) {
    try {
      ensure_faces(o, true, state.description.file, state.total_faces);
    } catch (const InputError& e) {
      throw e.relocated(sd.where);
    }
    if (o.mesh.faces.empty())
      state.warnings.push_back(sd.where.to_string() + ": object '" + printable(o.name) +
                               "' has no faces, so its section is only the points where its "
                               "edges cross the hyperplane; expected a polytope, an OFF file "
                               "with faces or a mesh with \"faces\" for a section with edges");
    if (o.style.face_opacity <= 0) state.total_faces += drawn_polygons(o.mesh).polygons;
    slice.tables = section_tables(o.mesh);
  }
  return slice;
}

}  // namespace ndr
