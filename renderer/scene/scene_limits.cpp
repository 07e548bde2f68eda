#include <ndrender/core/error.h>
#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_limits.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ndr {

DrawnPolygons drawn_polygons(const FaceSize& size, bool faces, bool cells) {
  DrawnPolygons d;
  if (faces) d = {size.faces, size.face_corners};
  if (cells && size.faces > 0) {
    d.polygons += size.cell_faces;
    d.corners += size.cell_faces * size.face_corners / size.faces;
  }
  return d;
}

DrawnPolygons drawn_polygons(const WireMesh& mesh) {
  // The renderer draws mesh.faces (drawn cells are faces of their own: geometry/shrunk_cells.h);
  // the cell lists only cost their indices, counted as corners.
  return {static_cast<double>(mesh.faces.size()),
          static_cast<double>(mesh.faces.index.size() + mesh.cells.index.size())};
}

double estimated_face_bytes(const DrawnPolygons& d) {
  return d.polygons * (kFaceListBytes + kFaceFrameBytes) +
         d.corners * (kFaceCornerListBytes + kFaceCornerFrameBytes);
}

std::string face_size_problem(const DrawnPolygons& drawn, double so_far, double mesh_bytes) {
  const double bytes = estimated_face_bytes(drawn);
  if (drawn.polygons + so_far <= kMaxFaces && bytes + mesh_bytes <= kMaxSceneBytes) return {};
  return format_count(drawn.polygons) + " faces to draw (about " + format_bytes(bytes) +
         (so_far > 0 ? ", with " + format_count(so_far) + " faces of the objects before it" : "") +
         "); the limit is " + format_count(kMaxFaces) + " faces and about " +
         format_bytes(kMaxSceneBytes) + " for the whole scene";
}

namespace {

// Trail vertices × dot frames: the points TrailPaths traces once.
double trail_path_points(const Trail& t, int frame_count) {
  return static_cast<double>(t.vertices.size()) * ((std::max(1, frame_count) - 1) / t.step() + 1);
}

RenderMemory render_memory(const Scene& scene, bool depth_plane) {
  RenderMemory m;
  double drawn_faces = 0;
  for (const SceneObject& o : scene.objects)
    if (o.draws_faces()) drawn_faces += drawn_polygons(o.mesh).polygons;
  if (drawn_faces > 0) m.geometry += std::min(kFaceBufferBytes, drawn_faces * kFaceBufferFaceBytes);
  m.reading = scene.read_bytes;
  m.motion = scene.camera.motion.memory_bytes();
  for (const SceneObject& o : scene.objects) {
    m.motion += o.motion.memory_bytes();
    const double v = static_cast<double>(o.mesh.vertices.cols());
    const double e = static_cast<double>(o.mesh.edges.size());
    m.meshes += v * 8.0 * scene.dim + e * 8;
    m.geometry += estimated_bytes({v, e}, scene.dim) - (v * 8.0 * scene.dim + e * 8);
    const DrawnPolygons drawn = drawn_polygons(o.mesh);
    m.meshes += drawn.polygons * kFaceListBytes + drawn.corners * kFaceCornerListBytes;
    if (o.style.face_opacity > 0)
      m.geometry += drawn.polygons * kFaceFrameBytes + drawn.corners * kFaceCornerFrameBytes;
    for (const Trail& t : o.trails) {
      m.trail_paths += kTrailPathBytes * trail_path_points(t, scene.animation.frame_count);
      m.trail_dots += kTrailDotBytes * static_cast<double>(t.vertices.size()) *
                      t.most_shown(scene.animation.frame_count);
    }
  }
  m.framebuffer = static_cast<double>(scene.image.width) * scene.image.height *
                  (kPixelBytes + (depth_plane ? kDepthPixelBytes : 0));
  return m;
}

// What to change when one frame does not fit: the advice for the largest part.
std::string too_large_advice(const RenderMemory& m) {
  const double trails = m.trail_paths + m.trail_dots;
  if (trails >= m.framebuffer && trails >= m.meshes + m.geometry)
    return "use fewer trail vertices, a shorter trail \"length\" or a larger \"every\"";
  if (m.framebuffer >= m.meshes + m.geometry) return "render a smaller image (--width/--height)";
  return "use smaller meshes";
}

}  // namespace

SceneCost estimate_cost(const Scene& scene, bool depth_plane) {
  SceneCost cost;
  for (const SceneObject& o : scene.objects) {
    cost.vertices += static_cast<double>(o.mesh.vertices.cols());
    cost.edges += static_cast<double>(o.mesh.edges.size());
    if (o.style.face_opacity > 0) cost.faces += drawn_polygons(o.mesh).polygons;
    if (o.draws_dots()) cost.dots += static_cast<double>(o.mesh.vertices.cols());
    for (const Trail& t : o.trails) {
      cost.trail_dots +=
          static_cast<double>(t.vertices.size()) * t.most_shown(scene.animation.frame_count);
      cost.trail_path_points += trail_path_points(t, scene.animation.frame_count);
    }
  }
  cost.edge_draws = cost.edges * scene.animation.frame_count;
  const double pixels = static_cast<double>(scene.image.width) * scene.image.height;
  cost.frame_seconds = cost.edges * kEdgeSeconds + (cost.dots + cost.trail_dots) * kDotSeconds +
                       cost.faces * pixels * kFacePixelSeconds + pixels * kPixelSeconds;
  cost.memory = render_memory(scene, depth_plane);
  cost.bytes = cost.memory.peak(1);
  return cost;
}

std::string slow_frame_warning(const Scene& scene) {
  const SceneCost cost = estimate_cost(scene);
  // A scene too large to render is refused with its own message (frames_in_flight_that_fit).
  if (cost.frame_seconds <= kSlowFrameSeconds || cost.memory.total(1) > kMaxSceneBytes) return {};
  return scene.source_path + ": one frame is estimated at about " +
         format_count(cost.frame_seconds) + " s of one core's time (" + format_count(cost.edges) +
         " edges, " + format_count(cost.faces) + " faces, " +
         format_count(cost.dots + cost.trail_dots) + " dots, " + std::to_string(scene.image.width) +
         "×" + std::to_string(scene.image.height) + " pixels), over " +
         number_text(kSlowFrameSeconds, 2) +
         " s; expected a first look at one small frame (--frames 0 --width 480 --height 270) "
         "before the whole animation";
}

int frames_in_flight_that_fit(const Scene& scene, bool depth_plane) {
  const SceneCost cost = estimate_cost(scene, depth_plane);
  const RenderMemory& m = cost.memory;
  if (m.total(1) > kMaxSceneBytes) {
    throw InputError(SourceLocation{scene.source_path, 0, 0, ""},
                     "too large to render: one frame needs about " + format_bytes(m.total(1)) +
                         " of memory (trail dots " + format_bytes(m.trail_dots) + ": " +
                         format_count(cost.trail_dots) + " a frame; trail paths " +
                         format_bytes(m.trail_paths) + "; framebuffer " +
                         format_bytes(m.framebuffer) + "; meshes " +
                         format_bytes(m.meshes + m.geometry) + "), over the limit of " +
                         format_bytes(kMaxSceneBytes) + "; " + too_large_advice(m));
  }
  const double fit = std::floor((kMaxSceneBytes - m.once()) / m.per_frame());
  return static_cast<int>(std::clamp(fit, 1.0, 1e6));
}

}  // namespace ndr
