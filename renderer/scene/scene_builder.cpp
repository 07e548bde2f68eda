#include <ndrender/core/input_errors.h>
#include <ndrender/scene/build_state.h>
#include <ndrender/scene/faces_and_cells.h>
#include <ndrender/scene/gaussian_builder.h>
#include <ndrender/scene/overlay_builder.h>
#include <ndrender/scene/pose_path_builder.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_settings_builder.h>
#include <ndrender/scene/scene_size_check.h>
#include <ndrender/scene/scene_value_check.h>
#include <ndrender/scene/schlegel_view.h>
#include <ndrender/scene/shape_builder.h>
#include <ndrender/scene/slice_builder.h>
#include <ndrender/scene/style_builder.h>

#include <algorithm>
#include <filesystem>

namespace ndr {
namespace {

// The name becomes the default output folder out/<name> and goes into exported files: one path
// component of safe characters, never a way out of out/ or into a file's syntax.
std::string scene_name(const Located<std::string>& name) {
  const std::string& s = name.value;
  const bool safe_characters = std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.';  // ASCII only, whatever the locale
  });
  if (s.empty() || s[0] == '.' || !safe_characters)
    fail(name.where, "the scene's name is \"" + printable(s) +
                         "\"; expected a non-empty name of letters, digits, '-', '_' and '.' "
                         "that does not start with '.' (it names the output folder out/<name>)");
  return s;
}

std::string object_name(const BuildState& state, const ObjectDescription& od, std::size_t index) {
  if (od.name) return od.name->value;
  const ShapeDescription& shape = od.shape;
  std::string name = shape.file ? std::filesystem::path(shape.file->value).stem().string()
                                : to_string(shape.type.value);
  if (state.description.objects.size() > 1) name += " " + std::to_string(index);
  return name;
}

SceneObject object(BuildState& state, const ObjectDescription& od, std::size_t index) {
  SceneObject o;
  const ShapeDescription& shape = od.shape;
  o.name = object_name(state, od, index);
  OffPolytope off_colors;  // an OFF file's colours per element (its mesh is o.mesh)
  o.mesh = object_mesh(state, shape, o, off_colors);
  o.faced_shape = faced_shape(shape.type.value);
  if (shape.scale) o.mesh.vertices *= checked(*shape.scale, scene_key::kShapeScale);
  if (shape.type.value == ShapeType::kGaussian) {
    o.gaussian = gaussian_path(state, shape, od.interpolation, od.ease);
    o.gaussian_scale = value_or<double>(shape.sigma, scene_key::kSigma);
    if (shape.gaussian_keys)
      for (const GaussianKeyDescription& k : *shape.gaussian_keys) state.note_frame(k.frame);
  }
  o.style = style(od.style);
  for (const TrailDescription& t : od.trails) o.trails.push_back(trail(t, o.mesh.vertices.cols()));
  faces_and_cells(state, od, o);
  per_element_colors(shape, od, off_colors, o);
  if (od.tour) {
    o.motion = tour_path(state, *od.tour, od, o.mesh.vertices, &o.tour);
  } else {
    o.motion =
        pose_path(state, od.keys, od.interpolation, scene_key::kObjectInterpolation, od.ease);
    state.note_frames(od.keys);
  }
  o.slice = object_slice(state, od, o);
  return o;
}

}  // namespace

Scene build_scene(const SceneDescription& d, int threads) {
  Scene s;
  s.source_path = d.file;
  s.read_bytes = d.read_bytes;
  // Every error found, not only the first (core/input_errors.h): the objects are built one by
  // one, each error recorded, then the camera, animation and image; the overlay and the spins,
  // which refer to the objects, only when every object was built.
  InputErrorList errors;
  const auto attempt = [&errors](auto&& part) {
    try {
      part();
    } catch (const InputError&) {
      errors.add_current();
    }
  };
  attempt([&] {
    s.name = d.name ? scene_name(*d.name) : std::filesystem::path(d.file).stem().string();
  });
  BuildState state(d, threads);
  try {
    state.dim = static_cast<int>(checked(d.dim, scene_key::kDim));
    // Before anything is generated: a scene too large stops here.
    check_predicted_sizes(state);
  } catch (const InputError&) {
    errors.add_current();
    errors.throw_if_any();
  }
  s.dim = state.dim;
  for (std::size_t i = 0; i < d.objects.size(); ++i) {
    attempt([&] {
      s.objects.push_back(object(state, d.objects[i], i));
      state.total.vertices += static_cast<double>(s.objects.back().mesh.vertices.cols());
      state.total.edges += static_cast<double>(s.objects.back().mesh.edges.size());
    });
  }
  const bool every_object = s.objects.size() == d.objects.size();
  if (every_object) attempt([&] { hidden_line_warnings(state, s); });
  CameraDescription no_camera;
  no_camera.where = d.where;
  attempt([&] { s.camera = camera(state, d.camera ? *d.camera : no_camera); });
  attempt([&] { build_schlegel_view(state, d.camera ? *d.camera : no_camera, s); });
  attempt([&] { s.animation = animation(state); });
  attempt([&] { s.image = image(state); });
  if (every_object && errors.empty()) {
    attempt([&] { build_overlay(d, s); });
    attempt([&] { apply_spins(state, s); });
  }
  errors.throw_if_any();
  s.warnings = std::move(state.warnings);
  return s;
}

}  // namespace ndr
