#include "export/gltf_exporter.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "export/gltf_writer.h"
#include "render/eye_clearance.h"
#include "render/trail.h"

namespace ndr {

std::vector<int> gltf_key_frames(int first, int last, int max_keys) {
  NDR_DCHECK(last >= first);
  const int frames = last - first + 1;
  const int keys = std::clamp(max_keys, std::min(2, frames), frames);
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(keys));
  for (int i = 0; i < keys; ++i) {
    const int f =
        keys == 1 ? first
                  : first + static_cast<int>(std::lround(double(i) * (last - first) / (keys - 1)));
    if (out.empty() || out.back() != f) out.push_back(f);
  }
  return out;
}

namespace {

bool depth_cued(const ObjectStyle& s) {
  return s.depth_cue != DepthCue::kNone && s.depth_cue_strength > 0;
}

std::size_t estimate_bytes(const Scene& scene, std::size_t keys) {
  std::size_t bytes = keys > 1 ? 4 * keys * keys : 0;  // times + weights
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const SceneObject& obj = scene.objects[o];
    const std::size_t v = static_cast<std::size_t>(obj.mesh.vertices.cols());
    const std::size_t colour_keys = depth_cued(obj.style) ? keys : 1;
    bytes += 12 * v * keys + 16 * v * colour_keys + 8 * obj.mesh.edges.size();
    if (obj.style.vertex_radius_px > 0) bytes += 16 * v * colour_keys;
    for (int t = 0; t < static_cast<int>(obj.trails.size()); ++t) {
      const std::size_t dots = trail_dot_frames(scene, o, t).size() * obj.trails[t].vertices.size();
      bytes += 12 * dots * keys + 16 * dots;
    }
  }
  return bytes;
}

std::string unique_name(const std::string& wanted, std::set<std::string>& used, int index) {
  std::string name = wanted.empty() ? "object " + std::to_string(index) : wanted;
  // glTF allows duplicate names, but three.js's getObjectByName and Blender's objects need them
  // apart.
  for (int k = 2; used.count(name); ++k)
    name = (wanted.empty() ? "object" : wanted) + " " + std::to_string(k);
  used.insert(name);
  return name;
}

[[noreturn]] void behind_eye(const Scene& scene, const SceneObject& obj, std::uint32_t v,
                             int frame) {
  throw InputError(SourceLocation{scene.source_path, 0, 0, ""},
                   "glTF export: vertex " + std::to_string(v) + " of object '" + obj.name +
                       "' is behind an eye at frame " + std::to_string(frame) +
                       " (a glTF vertex cannot disappear); move the camera back (a larger eye "
                       "distance) or export "
                       "other --frames");
}

}  // namespace

namespace {

// The range, the cap and the size, checked before any projection work.
std::vector<int> checked_key_frames(const Scene& scene, const GltfExportOptions& options) {
  const int frame_count = std::max(1, scene.animation.frame_count);
  const FrameRange range = options.frames.value_or(FrameRange{0, frame_count - 1});
  if (range.first < 0 || range.last >= frame_count || range.first > range.last) {
    throw InputError("--frames " + std::to_string(range.first) + "-" + std::to_string(range.last) +
                     ": outside the animation's frames 0-" + std::to_string(frame_count - 1));
  }
  if (options.max_keys < 2 || options.max_keys > kMaxGltfMaxKeys) {
    throw InputError("--max-keys " + std::to_string(options.max_keys) + ": expected 2 … " +
                     std::to_string(kMaxGltfMaxKeys));
  }
  const std::vector<int> keys = gltf_key_frames(range.first, range.last, options.max_keys);
  const std::size_t bytes = estimate_bytes(scene, keys.size());
  if (bytes > kMaxGltfBufferBytes) {
    std::size_t vertices = 0;
    for (const auto& o : scene.objects)
      vertices += static_cast<std::size_t>(o.mesh.vertices.cols());
    throw InputError(SourceLocation{scene.source_path, 0, 0, ""},
                     "too large for glTF export: " + std::to_string(vertices) + " vertices × " +
                         std::to_string(keys.size()) + " keyed frames need about " +
                         std::to_string(bytes >> 20) + " MiB of vertex data, over the " +
                         std::to_string(kMaxGltfBufferBytes >> 20) +
                         " MiB limit; lower --max-keys or export fewer --frames");
  }
  return keys;
}

}  // namespace

namespace {

// The keyed frames' times, the interpolation and the scene's extras.
void set_timeline(LineAnimation& a, const View3d& view, const FrameRange& range,
                  const std::vector<int>& keys, const GltfExportOptions& options) {
  const Scene& scene = view.scene();
  a.key_frames = keys;
  const double fps = scene.animation.fps > 0 ? scene.animation.fps : 30.0;
  for (int f : keys) a.key_times.push_back((f - range.first) / fps);
  a.interpolation = options.interpolation;
  a.animation_name = scene.name.empty() ? "animation" : scene.name;
  a.extras = {
      {"generator", "ndrender export gltf"},
      {"n", scene.dim},
      {"source", scene.source_path},
      {"scene", scene.name},
      {"fps", fps},
      {"frame_count", std::max(1, scene.animation.frame_count)},
      {"frames", {range.first, range.last}},
      {"key_frames", keys},
      {"interpolation", options.interpolation == KeyInterpolation::kLinear ? "LINEAR" : "STEP"},
      {"axes", "glTF (x, y, z) = (y1, y2, -y3): the projection chain stopped at 3-D"},
      {"eye",
       {{"position", {0.0, 0.0, view.last_step().eye_distance}},
        {"focal_length", view.last_step().focal_length},
        {"perspective", view.last_step().perspective}}},
  };
}

// Stream 0: the mesh's vertices at every key; colours 0: edge colours; colours 1: vertex colours
// (when the style draws vertex dots). Colours are keyed only when depth cueing changes them.
void add_vertex_streams(LineMesh& mesh, const View3d& view, int o, const std::vector<int>& keys) {
  const Scene& scene = view.scene();
  const SceneObject& obj = scene.objects[o];
  const ObjectStyle& style = obj.style;
  const auto nv = obj.mesh.vertices.cols();
  const bool cued = depth_cued(style);
  const bool dots = style.vertex_radius_px > 0;
  mesh.positions.resize(1);
  mesh.colors.resize(dots ? 2 : 1);
  std::vector<std::optional<View3dPoint>> pts;
  for (int f : keys) {
    view.vertices(o, f, pts);
    Eigen::Matrix3Xf p(3, nv);
    Eigen::Matrix4Xf ce(4, nv), cv(4, dots ? nv : 0);
    for (Eigen::Index j = 0; j < nv; ++j) {
      const auto& q = pts[static_cast<std::size_t>(j)];
      if (!q) behind_eye(scene, obj, static_cast<std::uint32_t>(j), f);
      p.col(j) = gltf_from_view3(q->p);
      ce.col(j) = view.cued_colour(style.edge_color, style, q->depth);
      if (dots) cv.col(j) = view.cued_colour(style.vertex_color, style, q->depth);
    }
    mesh.positions[0].keys.push_back(std::move(p));
    if (cued || mesh.colors[0].keys.empty()) {
      mesh.colors[0].keys.push_back(std::move(ce));
      if (dots) mesh.colors[1].keys.push_back(std::move(cv));
    }
  }
}

// The "edges" LINES primitive (loops on one vertex draw nothing) and the "vertices" POINTS.
void add_edge_and_vertex_primitives(LineMesh& mesh, const SceneObject& obj) {
  LinePrimitive edges{"edges", LineMode::kLines, 0, 0, {}};
  edges.indices.reserve(2 * obj.mesh.edges.size());
  for (const Edge& e : obj.mesh.edges) {
    if (e[0] == e[1]) continue;
    edges.indices.push_back(e[0]);
    edges.indices.push_back(e[1]);
  }
  if (!edges.indices.empty()) mesh.primitives.push_back(std::move(edges));
  if (obj.style.vertex_radius_px > 0)
    mesh.primitives.push_back({"vertices", LineMode::kPoints, 0, 1, {}});
}

// Trail t as stream 1 + t: one point per (trail vertex, dot frame), at the dot's fixed position
// when the key frame shows it (Trail::shows), otherwise on its vertex's current position.
void add_trail(LineMesh& mesh, const View3d& view, int o, int t, const std::vector<int>& keys) {
  const Scene& scene = view.scene();
  const SceneObject& obj = scene.objects[o];
  const Trail& trail = obj.trails[t];
  if (trail.vertices.empty()) return;
  const std::vector<int> dot_frames = trail_dot_frames(scene, o, t);
  const auto nd = static_cast<Eigen::Index>(dot_frames.size() * trail.vertices.size());
  // Where each trail vertex is at each dot frame (fixed: dots stay where they were drawn).
  Eigen::Matrix3Xf at_dot(3, nd);
  for (std::size_t s = 0; s < trail.vertices.size(); ++s) {
    for (std::size_t d = 0; d < dot_frames.size(); ++d) {
      const auto q = view.vertex(o, trail.vertices[s], dot_frames[d]);
      if (!q) behind_eye(scene, obj, trail.vertices[s], dot_frames[d]);
      at_dot.col(static_cast<Eigen::Index>(s * dot_frames.size() + d)) = gltf_from_view3(q->p);
    }
  }
  KeyedPositions stream;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    Eigen::Matrix3Xf p(3, nd);
    for (std::size_t s = 0; s < trail.vertices.size(); ++s) {
      const Eigen::Vector3f head = mesh.positions[0].keys[k].col(trail.vertices[s]);
      for (std::size_t d = 0; d < dot_frames.size(); ++d) {
        const auto col = static_cast<Eigen::Index>(s * dot_frames.size() + d);
        p.col(col) = trail.shows(dot_frames[d], keys[k]) ? Eigen::Vector3f(at_dot.col(col)) : head;
      }
    }
    stream.keys.push_back(std::move(p));
  }
  const float alpha = std::clamp(obj.style.opacity, 0.0f, 1.0f);
  KeyedColors colour;
  colour.keys.push_back(
      Eigen::Vector4f(trail.color.r, trail.color.g, trail.color.b, alpha).replicate(1, nd));
  mesh.positions.push_back(std::move(stream));
  mesh.colors.push_back(std::move(colour));
  mesh.primitives.push_back({"trail " + std::to_string(t),
                             LineMode::kPoints,
                             static_cast<int>(mesh.positions.size()) - 1,
                             static_cast<int>(mesh.colors.size()) - 1,
                             {}});
}

// The rule of check and render (render/eye_clearance.h), at the exported frames: a vertex behind an
// eye cannot disappear from a glTF mesh, so the scene is refused where they warn.
void refuse_vertices_behind_eyes(const Scene& scene, const std::vector<int>& frames) {
  const std::vector<std::string> problems =
      eye_clearance_messages(scene, check_eye_clearance(scene, frames));
  if (!problems.empty())
    throw InputError(SourceLocation{scene.source_path, 0, 0, ""}, "glTF export: " + problems[0]);
}

}  // namespace

LineAnimation build_line_animation(const View3d& view, const GltfExportOptions& options) {
  const Scene& scene = view.scene();
  const int frame_count = std::max(1, scene.animation.frame_count);
  const FrameRange range = options.frames.value_or(FrameRange{0, frame_count - 1});
  const std::vector<int> keys = checked_key_frames(scene, options);
  refuse_vertices_behind_eyes(scene, keys);

  LineAnimation a;
  set_timeline(a, view, range, keys, options);
  std::set<std::string> used_names;
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const SceneObject& obj = scene.objects[o];
    LineMesh mesh;
    mesh.name = unique_name(obj.name, used_names, o);
    mesh.extras = {{"object", obj.name},
                   {"vertices", obj.mesh.vertices.cols()},
                   {"edges", obj.mesh.edges.size()},
                   {"gaussian", obj.gaussian.has_value()}};
    add_vertex_streams(mesh, view, o, keys);
    add_edge_and_vertex_primitives(mesh, obj);
    for (int t = 0; t < static_cast<int>(obj.trails.size()); ++t) add_trail(mesh, view, o, t, keys);
    if (!mesh.primitives.empty()) a.meshes.push_back(std::move(mesh));
  }
  if (a.meshes.empty()) {
    throw InputError(SourceLocation{scene.source_path, 0, 0, ""},
                     "glTF export: the scene has nothing to draw");
  }
  return a;
}

void export_gltf(const Scene& scene, const std::filesystem::path& path,
                 const GltfExportOptions& options) {
  check_gltf_output_path(path);  // before the work, not after it
  checked_key_frames(scene, options);
  const View3d view(scene);
  write_gltf(build_line_animation(view, options), path);
}

}  // namespace ndr
