#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/export/face_drawing.h>
#include <ndrender/export/pov_exporter.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/projection/trail.h>

#include <algorithm>
#include <cmath>
#include <system_error>

namespace ndr {
namespace fs = std::filesystem;

namespace {

// Straight RGBA → POV colour. A ray crosses a cone or sphere through two surfaces, each
// transmitting t, so the stroke lets t² of the background through and shows c·(1 − t²):
// t = √(1 − α) gives exactly "c over background with opacity α" (measured: t = 0.5 black on
// white renders linear 0.25, not 0.5).
float transmit_for(float alpha) { return std::sqrt(std::clamp(1.0f - alpha, 0.0f, 1.0f)); }
PovColor pov_colour(const Eigen::Vector4f& c) { return {c[0], c[1], c[2], transmit_for(c[3])}; }
// A triangle is one flat surface: it lets 1 − α through.
PovColor pov_face_colour(const Eigen::Vector4f& c) {
  return {c[0], c[1], c[2], std::clamp(1.0f - c[3], 0.0f, 1.0f)};
}

// The object's faces or cells (face_drawing.h) at `frame` as one mesh2: colour per triangle the
// mean of its corners' depth-cued face colours, alpha × face_opacity. A triangle with a corner
// behind an eye of the steps n … 4 is left out (the rasteriser clips it in that space).
PovMesh face_mesh(const View3d& view, int o, const FaceDrawing& d, int frame) {
  PovMesh m;
  const ObjectStyle& style = view.scene().objects[o].style;
  std::vector<std::optional<View3dPoint>> pts;
  view.points(o, frame, d.points, pts);
  std::vector<Eigen::Vector4f> colour(pts.size());
  m.vertices.resize(pts.size(), Eigen::Vector3d::Zero());
  for (std::size_t j = 0; j < pts.size(); ++j) {
    if (!pts[j]) continue;
    m.vertices[j] = pts[j]->p;
    colour[j] = view.cued_colour(d.colors[j], style, pts[j]->depth);
  }
  for (const Triangle& t : d.triangles) {
    if (!pts[t[0]] || !pts[t[1]] || !pts[t[2]]) continue;
    Eigen::Vector4f c = (colour[t[0]] + colour[t[1]] + colour[t[2]]) / 3.0f;
    c[3] *= d.opacity;
    m.triangles.push_back(t);
    m.colors.push_back(pov_face_colour(c));
  }
  return m;
}

// The part of a–b in front of the last eye (w = z + d > near), or nullopt. The same clip as the
// rasteriser's (projection_chain.cpp), in the 3-D view where the segment is still straight.
std::optional<std::pair<View3dPoint, View3dPoint>> clip_to_last_eye(View3dPoint a, View3dPoint b,
                                                                    const PovLastStep& step,
                                                                    double near) {
  if (!step.perspective) return std::make_pair(a, b);
  const double wa = a.p.z() + step.eye_distance, wb = b.p.z() + step.eye_distance;
  if (wa <= near && wb <= near) return std::nullopt;
  if (wa <= near || wb <= near) {
    View3dPoint& behind = wa <= near ? a : b;
    const View3dPoint& front = wa <= near ? b : a;
    const double wbh = wa <= near ? wa : wb, wf = wa <= near ? wb : wa;
    const double t = (near - wbh) / (wf - wbh);
    behind.p += t * (front.p - behind.p);
    behind.depth += t * (front.depth - behind.depth);
  }
  return std::make_pair(a, b);
}

std::size_t objects_per_frame(const Scene& scene) {
  std::size_t n = 0;
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const SceneObject& obj = scene.objects[o];
    n += obj.mesh.edges.size();
    n += face_drawing_points(obj);  // ≥ its triangles; a mesh2 triangle costs far less than 1 KB
    if (obj.style.vertex_radius_px > 0) n += static_cast<std::size_t>(obj.mesh.vertices.cols());
    for (int t = 0; t < static_cast<int>(obj.trails.size()); ++t) {
      n += trail_dot_frames(scene, o, t).size() * obj.trails[t].vertices.size();
    }
  }
  return n;
}

void make_output_folder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputError(dir.string(), "is a file, expected the folder for the .pov frames");
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir.string(), "cannot create the output folder: " + ec.message());
}

}  // namespace

PovFrame build_pov_frame(const View3d& view, int frame, PovLook look) {
  const Scene& scene = view.scene();
  const PovLastStep& step = view.last_step();
  const PovImageFraming fr = view.image_framing();
  // The rasteriser's near plane of the last step (projection_chain.cpp: 1% of the eye distance).
  const double near = view.chain().step_count() > 0
                          ? view.chain().near_distance(view.chain().step_count() - 1)
                          : 0.0;

  PovFrame out;
  out.title = "ndrender: scene '" + scene.name + "' (" + std::to_string(scene.dim) + "-D), frame " +
              std::to_string(frame);
  out.width = scene.image.width;
  out.height = scene.image.height;
  out.background = scene.image.background;
  out.look = look;
  double z_min = 0;

  // Beauty look: one world radius per stroke kind, the flat look's radius at the view's origin
  // (z = 0), so the strokes keep their pixel size where the object is and shrink with distance.
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  auto radius = [&](const Eigen::Vector3d& p, double px) {
    return look == PovLook::kFlat ? pixels_to_world(step, fr, p, px)
                                  : pixels_to_world(step, fr, origin, px);
  };

  std::vector<std::optional<View3dPoint>> pts;
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const SceneObject& obj = scene.objects[o];
    const ObjectStyle& style = obj.style;
    view.vertices(o, frame, pts);
    for (const auto& q : pts) {
      if (q) z_min = std::min(z_min, q->p.z());
    }
    const double half_width = 0.5 * style.edge_width_px;
    if (half_width > 0) {
      for (const Edge& e : obj.mesh.edges) {
        const auto& a = pts[e[0]];
        const auto& b = pts[e[1]];
        if (!a || !b) continue;  // behind an eye of the steps n … 4 (see the header)
        const auto seg = clip_to_last_eye(*a, *b, step, near);
        if (!seg) continue;
        const Eigen::Vector4f ca = view.cued_colour(style.edge_color, style, seg->first.depth);
        const Eigen::Vector4f cb = view.cued_colour(style.edge_color, style, seg->second.depth);
        PovStroke s{seg->first.p, seg->second.p, radius(seg->first.p, half_width),
                    radius(seg->second.p, half_width), pov_colour(0.5f * (ca + cb))};
        if (!is_degenerate(s)) out.strokes.push_back(s);
      }
    }
    if (style.vertex_radius_px > 0) {
      for (const auto& q : pts) {
        if (!q || (step.perspective && q->p.z() + step.eye_distance <= near)) continue;
        out.dots.push_back({q->p, radius(q->p, style.vertex_radius_px),
                            pov_colour(view.cued_colour(style.vertex_color, style, q->depth))});
      }
    }
    if (draws_faces(obj)) {
      PovMesh m = face_mesh(view, o, face_drawing(obj), frame);
      if (!m.triangles.empty()) out.meshes.push_back(std::move(m));
    }
    for (int t = 0; t < static_cast<int>(obj.trails.size()); ++t) {
      const Trail& trail = obj.trails[t];
      if (trail.dot_radius_px <= 0) continue;
      const PovColor colour{trail.color.r, trail.color.g, trail.color.b,
                            transmit_for(style.opacity)};
      for (std::uint32_t v : trail.vertices) {
        for (int k : trail_dot_frames(scene, o, t)) {
          if (!trail.shows(k, frame)) continue;
          const auto q = view.vertex(o, v, k);
          if (!q || (step.perspective && q->p.z() + step.eye_distance <= near)) continue;
          out.dots.push_back({q->p, radius(q->p, trail.dot_radius_px), colour});
        }
      }
    }
  }
  // Orthographic rays start at the camera's location: put it behind everything.
  out.camera = match_pov_camera(step, fr, z_min - 1.0 - std::abs(z_min));
  return out;
}

std::vector<PovrayJob> export_pov(const Scene& scene, const fs::path& dir,
                                  const PovExportOptions& options) {
  const int frame_count = std::max(1, scene.animation.frame_count);
  const FrameRange range = options.frames.value_or(FrameRange{0, frame_count - 1});
  if (range.first < 0 || range.last >= frame_count || range.first > range.last) {
    throw InputError("--frames " + std::to_string(range.first) + "-" + std::to_string(range.last) +
                     ": outside the animation's frames 0-" + std::to_string(frame_count - 1));
  }
  const std::size_t objects = objects_per_frame(scene);
  if (objects > kMaxPovObjectsPerFrame) {
    throw InputError(
        SourceLocation{scene.source_path, 0, 0, ""},
        "too large for POV-Ray export: " + std::to_string(objects) +
            " edges, vertices, trail dots and face corners per frame, over the limit of " +
            std::to_string(kMaxPovObjectsPerFrame) + " (each costs POV-Ray about 1 KB to parse: " +
            std::to_string(objects >> 10) + " MB a frame)");
  }
  if (options.render && !find_povray())
    run_povray({}, {});  // the one-line "povray not found" error, before any work
  make_output_folder(dir);

  const View3d view(scene);
  std::vector<PovrayJob> jobs;
  for (int f = range.first; f <= range.last; ++f) {
    const fs::path pov = frame_path(dir, f, frame_count, ".pov");
    write_file_atomically(pov, pov_source(build_pov_frame(view, f, options.look)));
    jobs.push_back({f, pov, frame_path(dir, f, frame_count, ".png")});
  }
  if (options.render) {
    PovrayOptions ro;
    ro.width = scene.image.width;
    ro.height = scene.image.height;
    ro.parallel = options.parallel;
    ro.quality = options.quality;
    run_povray(jobs, ro);
  }
  return jobs;
}

}  // namespace ndr
