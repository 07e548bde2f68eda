#include <ndrender/core/error.h>
#include <ndrender/export/view_3d.h>
#include <ndrender/projection/view_transform.h>
#include <ndrender/raster/depth_cue.h>

namespace ndr {
namespace {

// A glTF line mesh keeps its vertices and edges from frame to frame, and both exports draw edges
// straight: a section that changes from frame to frame and stereographic arcs are not theirs.
const Scene& exportable(const Scene& scene) {
  const SourceLocation where{scene.source_path, 0, 0, ""};
  for (const SceneObject& o : scene.objects)
    if (o.slice)
      throw InputError(where, "object '" + printable(o.name) +
                                  "' is sliced: glTF and POV-Ray exports keep an object's "
                                  "vertices and edges whole, not a section that changes from "
                                  "frame to frame; expected a scene without \"slice\" (`ndrender "
                                  "export off` writes one frame's section)");
  if (scene.camera.kind == ProjectionKind::kStereographic)
    throw InputError(where,
                     "a stereographic camera draws edges as arcs, which glTF and POV-Ray exports "
                     "(straight lines and cylinders) cannot show; expected a perspective or "
                     "orthographic camera, or `ndrender render`");
  return scene;
}

}  // namespace

View3d::View3d(const Scene& scene)
    : scene_(exportable(scene)),
      chain_(scene.camera, scene.dim),
      framing_(fit_framing(scene, chain_)) {
  if (chain_.step_count() == 0) {
    last_ = {false, 1.0, 0.0};  // 2-D: the image plane is the view itself
  } else {
    const int s = chain_.step_count() - 1;
    last_ = {chain_.kind() == ProjectionKind::kPerspective, chain_.focal_length(s),
             chain_.eye_distance(s)};
  }
}

PovImageFraming View3d::image_framing() const {
  return {framing_.width, framing_.height, framing_.scale, framing_.centre};
}

std::optional<View3dPoint> View3d::to_3d(std::vector<double>& y) const {
  if (scene_.dim == 2) return View3dPoint{{y[0], y[1], 0.0}, 0.0};
  const auto p = chain_.project_to_3d_in_place(y);
  if (!p) return std::nullopt;
  // The rasteriser's depth adds the last step's w_3 = y_3 + d_3 (projection_chain.h).
  return View3dPoint{p->view3, p->depth + p->view3.z() + last_.eye_distance};
}

void View3d::vertices(int object, double t, std::vector<std::optional<View3dPoint>>& out) const {
  points(object, t, scene_.objects[object].mesh.vertices, out);
}

void View3d::points(int object, double t, const Eigen::MatrixXd& in,
                    std::vector<std::optional<View3dPoint>>& out) const {
  const SceneObject& o = scene_.objects[object];
  const AffineMap map = view_from_object(scene_, o, t);
  const Eigen::Index count = in.cols();
  out.assign(static_cast<std::size_t>(count), std::nullopt);
  std::vector<double> y(static_cast<std::size_t>(scene_.dim));
  Eigen::Map<Eigen::VectorXd> view(y.data(), scene_.dim);
  for (Eigen::Index j = 0; j < count; ++j) {
    view.noalias() = map.linear * in.col(j) + map.offset;
    out[static_cast<std::size_t>(j)] = to_3d(y);
  }
}

std::optional<View3dPoint> View3d::vertex(int object, std::uint32_t v, double t) const {
  const SceneObject& o = scene_.objects[object];
  const AffineMap map = view_from_object(scene_, o, t);
  std::vector<double> y(static_cast<std::size_t>(scene_.dim));
  Eigen::Map<Eigen::VectorXd>(y.data(), scene_.dim).noalias() =
      map.linear * o.mesh.vertices.col(v) + map.offset;
  return to_3d(y);
}

Eigen::Vector4f View3d::cued_colour(const LinearRgb& base, const ObjectStyle& style,
                                    double depth) const {
  const Rgba c = depth_cued_color(base, style, framing_.depth_fraction(depth));
  // Straight colour for formats without premultiplication; a fully transparent stroke keeps its
  // hue.
  if (c.a <= 0) return {base.r, base.g, base.b, 0.0f};
  return {c.r / c.a, c.g / c.a, c.b / c.a, c.a};
}

}  // namespace ndr
