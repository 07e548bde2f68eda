#include <ndrender/core/ascii_lower.h>
#include <ndrender/core/error.h>
#include <ndrender/export/face_drawing.h>
#include <ndrender/export/gltf_exporter.h>
#include <ndrender/export/gltf_writer.h>
#include <ndrender/projection/eye_clearance.h>
#include <ndrender/projection/trail.h>
#include <ndrender/scene/scene_limits.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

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

std::size_t estimate_bytes(const Scene& scene, std::size_t keys, const GltfExportOptions& options) {
  std::size_t bytes = keys > 1 ? 4 * keys * keys : 0;  // times + weights
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const SceneObject& obj = scene.objects[o];
    const std::size_t v = static_cast<std::size_t>(obj.mesh.vertices.cols());
    const std::size_t colour_keys = depth_cued(obj.style) ? keys : 1;
    bytes += 12 * v * keys + 16 * v * colour_keys;
    const std::size_t e = obj.mesh.edges.size();
    switch (options.edges) {
      case GltfEdges::kLines:
        bytes += 8 * e;
        break;
      case GltfEdges::kTubes:  // 2·sides vertices and 2·sides triangles per edge
        bytes += e * kGltfTubeSides * (2 * (12 * keys + 16 * colour_keys) + 24);
        break;
      case GltfEdges::kRibbons:  // 4 vertices, 2 triangles
        bytes += e * (4 * (12 * keys + 16 * colour_keys) + 24);
        break;
    }
    if (options.faces) {
      const std::size_t p = face_drawing_points(obj);
      bytes += p * (12 * keys + 16 * colour_keys) + 12 * p;  // triangles: fewer than corners
    }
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
                   "glTF export: vertex " + std::to_string(v) + " of object '" +
                       printable(obj.name) + "' is behind an eye at frame " +
                       std::to_string(frame) +
                       " (a glTF vertex cannot disappear); move the camera back (a larger eye "
                       "distance) or export "
                       "other --frames");
}

}  // namespace

namespace {

std::string mib(double bytes) { return std::to_string(static_cast<long long>(bytes / (1 << 20))); }

// The range, the cap and the size, checked before any projection work: the data must fit the
// writer's buffer, and, when the file is known (`path`), the memory to write it must fit the
// memory limit of renders.
std::vector<int> checked_key_frames(const Scene& scene, const GltfExportOptions& options,
                                    const std::filesystem::path* path = nullptr) {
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
  const std::size_t bytes = estimate_bytes(scene, keys.size(), options);
  const double peak = path ? estimate_cost(scene).memory.meshes + gltf_peak_bytes(bytes, *path) : 0;
  if (bytes > kMaxGltfBufferBytes || peak > kMaxSceneBytes) {
    std::size_t vertices = 0;
    for (const auto& o : scene.objects)
      vertices += static_cast<std::size_t>(o.mesh.vertices.cols());
    std::string what = "too large for glTF export: " + std::to_string(vertices) + " vertices × " +
                       std::to_string(keys.size()) + " keyed frames need about " + mib(bytes) +
                       " MiB of vertex data, ";
    if (bytes > kMaxGltfBufferBytes) {
      what += "over the " + mib(kMaxGltfBufferBytes) + " MiB limit";
    } else {
      what += "and about " + mib(peak) + " MiB of memory to write a " +
              ascii_lower(path->extension().string()) + ", over the " + mib(kMaxSceneBytes) +
              " MiB limit";
    }
    throw InputError(SourceLocation{scene.source_path, 0, 0, ""},
                     what + "; lower --max-keys or export fewer --frames" +
                         (path && ascii_lower(path->extension().string()) == ".gltf"
                              ? " (a .glb needs half the memory)"
                              : ""));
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

// The edges that draw something (loops on one vertex draw nothing).
std::vector<Edge> drawn_edges(const SceneObject& obj) {
  std::vector<Edge> out;
  out.reserve(obj.mesh.edges.size());
  for (const Edge& e : obj.mesh.edges) {
    if (e[0] != e[1]) out.push_back(e);
  }
  return out;
}

// The "edges" LINES primitive.
void add_edge_lines(LineMesh& mesh, const SceneObject& obj) {
  LinePrimitive edges{"edges", LineMode::kLines, 0, 0, {}};
  for (const Edge& e : drawn_edges(obj)) {
    edges.indices.push_back(e[0]);
    edges.indices.push_back(e[1]);
  }
  if (!edges.indices.empty()) mesh.primitives.push_back(std::move(edges));
}

// The cross-section's axes n₁, n₂ for an edge a → b (view coordinates): n₁ ⟂ the edge and the
// view direction, n₂ = u × n₁ (gltf_exporter.h).
std::pair<Eigen::Vector3d, Eigen::Vector3d> section_axes(const Eigen::Vector3d& a,
                                                         const Eigen::Vector3d& b,
                                                         const PovLastStep& step) {
  Eigen::Vector3d u = b - a;
  const double len = u.norm();
  u = len > 0 ? Eigen::Vector3d(u / len) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d eye(0, 0, -step.eye_distance);
  const Eigen::Vector3d v =
      step.perspective ? Eigen::Vector3d(0.5 * (a + b) - eye) : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d n1 = u.cross(v);
  if (!(n1.norm() > 1e-9 * std::max(1.0, v.norm()))) {
    // The edge points at the eye: any axis across it.
    n1 = u.cross(std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  }
  n1.normalize();
  return {n1, u.cross(n1)};
}

// Edges as tubes or ribbons: a stream of their own (positions and edge colours per key) and a
// TRIANGLES primitive "edges" over it.
void add_edge_geometry(LineMesh& mesh, const View3d& view, int o, const std::vector<int>& keys,
                       const GltfExportOptions& options) {
  const Scene& scene = view.scene();
  const SceneObject& obj = scene.objects[o];
  const ObjectStyle& style = obj.style;
  const std::vector<Edge> edges = drawn_edges(obj);
  if (edges.empty()) return;
  const bool tubes = options.edges == GltfEdges::kTubes;
  const int ring = tubes ? kGltfTubeSides : 2;  // vertices around each end
  const auto per_edge = static_cast<Eigen::Index>(2 * ring);
  const auto nv = static_cast<Eigen::Index>(edges.size()) * per_edge;
  const double radius_px =
      options.edge_radius_px > 0 ? options.edge_radius_px : 0.5 * style.edge_width_px;
  const PovLastStep& step = view.last_step();
  const PovImageFraming framing = view.image_framing();
  const bool cued = depth_cued(style);

  KeyedPositions positions;
  KeyedColors colours;
  std::vector<std::optional<View3dPoint>> pts;
  for (int f : keys) {
    view.vertices(o, f, pts);
    Eigen::Matrix3Xf p(3, nv);
    Eigen::Matrix4Xf c(4, nv);
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const View3dPoint& a = *pts[edges[k][0]];  // present: add_vertex_streams checked them
      const View3dPoint& b = *pts[edges[k][1]];
      const auto [n1, n2] = section_axes(a.p, b.p, step);
      const Eigen::Index base = static_cast<Eigen::Index>(k) * per_edge;
      for (int end = 0; end < 2; ++end) {
        const View3dPoint& q = end == 0 ? a : b;
        const double r = pixels_to_world(step, framing, q.p, radius_px);
        const Eigen::Vector4f colour = view.cued_colour(style.edge_color, style, q.depth);
        for (int j = 0; j < ring; ++j) {
          Eigen::Vector3d offset;
          if (tubes) {
            const double t = 2 * M_PI * j / ring;
            offset = r * (std::cos(t) * n1 + std::sin(t) * n2);
          } else {
            offset = (j == 0 ? r : -r) * n1;
          }
          p.col(base + end * ring + j) = gltf_from_view3(q.p + offset);
          c.col(base + end * ring + j) = colour;
        }
      }
    }
    positions.keys.push_back(std::move(p));
    if (cued || colours.keys.empty()) colours.keys.push_back(std::move(c));
  }
  LinePrimitive prim{"edges",
                     LineMode::kTriangles,
                     static_cast<int>(mesh.positions.size()),
                     static_cast<int>(mesh.colors.size()),
                     {}};
  prim.indices.reserve(edges.size() * (tubes ? 6 * ring : 6));
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const auto base = static_cast<std::uint32_t>(k * per_edge);
    const auto r = static_cast<std::uint32_t>(ring);
    if (tubes) {
      for (std::uint32_t j = 0; j < r; ++j) {
        const std::uint32_t a0 = base + j, a1 = base + (j + 1) % r;
        const std::uint32_t b0 = a0 + r, b1 = a1 + r;
        prim.indices.insert(prim.indices.end(), {a0, a1, b0, a1, b1, b0});
      }
    } else {
      prim.indices.insert(prim.indices.end(),
                          {base, base + 1, base + 2, base + 1, base + 3, base + 2});
    }
  }
  mesh.positions.push_back(std::move(positions));
  mesh.colors.push_back(std::move(colours));
  mesh.primitives.push_back(std::move(prim));
}

// The faces or cells of the style (face_drawing.h) as a TRIANGLES primitive over their own
// stream: positions and depth-cued face colours (alpha × face_opacity) per key.
void add_faces(LineMesh& mesh, const View3d& view, int o, const std::vector<int>& keys) {
  const Scene& scene = view.scene();
  const SceneObject& obj = scene.objects[o];
  const FaceDrawing d = face_drawing(obj);
  if (d.empty()) return;
  const ObjectStyle& style = obj.style;
  const bool cued = depth_cued(style);
  const Eigen::Index np = d.points.cols();
  KeyedPositions positions;
  KeyedColors colours;
  std::vector<std::optional<View3dPoint>> pts;
  for (int f : keys) {
    view.points(o, f, d.points, pts);
    Eigen::Matrix3Xf p(3, np);
    Eigen::Matrix4Xf c(4, np);
    for (Eigen::Index j = 0; j < np; ++j) {
      const auto& q = pts[static_cast<std::size_t>(j)];
      // Inside the convex hull of vertices in front of the eyes, so in front too; kept as a check.
      if (!q) behind_eye(scene, obj, static_cast<std::uint32_t>(j), f);
      p.col(j) = gltf_from_view3(q->p);
      c.col(j) = view.cued_colour(d.colors[static_cast<std::size_t>(j)], style, q->depth);
      c(3, j) *= d.opacity;
    }
    positions.keys.push_back(std::move(p));
    if (cued || colours.keys.empty()) colours.keys.push_back(std::move(c));
  }
  LinePrimitive prim{"faces",
                     LineMode::kTriangles,
                     static_cast<int>(mesh.positions.size()),
                     static_cast<int>(mesh.colors.size()),
                     {}};
  prim.indices.reserve(3 * d.triangles.size());
  for (const Triangle& t : d.triangles) prim.indices.insert(prim.indices.end(), t.begin(), t.end());
  mesh.positions.push_back(std::move(positions));
  mesh.colors.push_back(std::move(colours));
  mesh.primitives.push_back(std::move(prim));
  mesh.extras["faces_drawn"] = d.polygons;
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

// The rule of check and render (projection/eye_clearance.h), at the exported frames: a vertex
// behind an eye cannot disappear from a glTF mesh, so the scene is refused where they warn.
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
    // Primitives in this order: edges, vertices, trails, faces (gltf_expect's order too).
    if (options.edges == GltfEdges::kLines)
      add_edge_lines(mesh, obj);
    else if (obj.style.edge_width_px > 0)
      add_edge_geometry(mesh, view, o, keys, options);
    if (obj.style.vertex_radius_px > 0)
      mesh.primitives.push_back({"vertices", LineMode::kPoints, 0, 1, {}});
    for (int t = 0; t < static_cast<int>(obj.trails.size()); ++t) add_trail(mesh, view, o, t, keys);
    if (options.faces) add_faces(mesh, view, o, keys);
    if (!mesh.primitives.empty()) a.meshes.push_back(std::move(mesh));
  }
  if (a.meshes.empty()) {
    throw InputError(SourceLocation{scene.source_path, 0, 0, ""},
                     "glTF export: the scene has nothing to draw");
  }
  if (options.faces && std::none_of(scene.objects.begin(), scene.objects.end(),
                                    [](const SceneObject& o) { return draws_faces(o); })) {
    throw InputError(SourceLocation{scene.source_path, 0, 0, ""},
                     "glTF export --faces: no object of the scene draws faces (a style with "
                     "face_opacity above 0 on a shape with faces; scenes/README.md)");
  }
  a.camera = gltf_camera(view, a);
  return a;
}

GltfCamera gltf_camera(const View3d& view, const LineAnimation& a) {
  const PovLastStep& step = view.last_step();
  const PovImageFraming fr = view.image_framing();
  const double f = step.focal_length, s = fr.scale;
  GltfCamera cam;
  cam.name = "ndrender camera";
  cam.perspective = step.perspective;
  Eigen::Vector3d forward(0, 0, -1);
  if (step.perspective) {
    cam.position = {0, 0, step.eye_distance};
    forward = Eigen::Vector3d(fr.centre.x(), fr.centre.y(), -f).normalized();
    cam.yfov = 2 * std::atan(0.5 * fr.height / (s * f));
    cam.aspect = double(fr.width) / fr.height;
  } else {
    cam.xmag = 0.5 * fr.width / (s * f);
    cam.ymag = 0.5 * fr.height / (s * f);
  }
  // The extent of everything exported, along the view.
  double z_max = -std::numeric_limits<double>::infinity(), near = z_max, far = -z_max;
  near = std::numeric_limits<double>::infinity();
  far = 0;
  for (const LineMesh& m : a.meshes) {
    for (const KeyedPositions& stream : m.positions) {
      for (const Eigen::Matrix3Xf& key : stream.keys) {
        for (Eigen::Index j = 0; j < key.cols(); ++j) {
          const Eigen::Vector3d p = key.col(j).cast<double>();
          z_max = std::max(z_max, p.z());
          if (step.perspective) {
            const double along = (p - cam.position).dot(forward);
            near = std::min(near, along);
            far = std::max(far, along);
          }
        }
      }
    }
  }
  if (!std::isfinite(z_max)) z_max = 0;
  if (!step.perspective) {
    // In front of everything, looking along −z (glTF orthographic znear may be 0).
    double z_min = z_max;
    for (const LineMesh& m : a.meshes)
      for (const KeyedPositions& stream : m.positions)
        for (const Eigen::Matrix3Xf& key : stream.keys)
          if (key.cols()) z_min = std::min<double>(z_min, key.row(2).minCoeff());
    const double margin = 1.0 + 0.1 * (z_max - z_min);
    cam.position = {fr.centre.x() / f, fr.centre.y() / f, z_max + margin};
    cam.znear = 0.5 * margin;
    cam.zfar = z_max - z_min + 2 * margin;
    return cam;
  }
  const double fallback = 0.01 * step.eye_distance;
  cam.znear = std::isfinite(near) && near > 0 ? 0.5 * near : fallback;
  cam.zfar = std::max(2 * far, 2 * cam.znear);
  // Camera frame: −z along `forward`, +y as close to glTF's +y as that allows.
  const Eigen::Vector3d z = -forward;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  const Eigen::Quaterniond q(r);
  cam.rotation = {q.x(), q.y(), q.z(), q.w()};
  return cam;
}

void export_gltf(const Scene& scene, const std::filesystem::path& path,
                 const GltfExportOptions& options) {
  check_gltf_output_path(path);  // before the work, not after it
  checked_key_frames(scene, options, &path);
  const View3d view(scene);
  write_gltf(build_line_animation(view, options), path);
}

}  // namespace ndr
