#include <ndrender/core/error.h>
#include <ndrender/core/number_text.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_summary.h>

#include <cstdio>

namespace ndr {
namespace {

std::string fixed(double x, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

std::string plural(double count, const char* one, const char* many) {
  return format_count(count) + " " + (count == 1 ? one : many);
}

}  // namespace

std::string summarize_scene(const Scene& scene) {
  const SceneCost cost = estimate_cost(scene);
  std::string s =
      "Scene \"" + printable(scene.name) + "\": n = " + std::to_string(scene.dim) + ", " +
      plural(scene.animation.frame_count, "frame", "frames") + " at " +
      fixed(scene.animation.fps,
            3 * (scene.animation.fps != static_cast<int>(scene.animation.fps))) +
      " fps, " + std::to_string(scene.image.width) + "×" + std::to_string(scene.image.height) +
      " pixels, " + std::string(scene_key::kProjectionNames[static_cast<int>(scene.camera.kind)]) +
      " camera" +
      (scene.camera.schlegel
           ? " (a Schlegel diagram of facet " + std::to_string(scene.camera.schlegel->facet) +
                 " of " + scene.objects[scene.camera.schlegel->object].name + ")"
           : "") +
      (scene.camera.scale ? " with a fixed scale" : " fitted to the animation") + ". " +
      plural(static_cast<double>(scene.objects.size()), "object", "objects") + ": ";
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    s += (i ? "; " : "") + printable(o.name) + " (" +
         plural(static_cast<double>(o.mesh.vertices.cols()), "vertex", "vertices") + ", " +
         plural(static_cast<double>(o.mesh.edges.size()), "edge", "edges");
    if (o.slice && o.style.face_opacity > 0)
      s += ", its section's faces drawn";
    else if (o.draws_faces())
      s += ", " + plural(static_cast<double>(o.mesh.faces.size()), "face", "faces") +
           (o.mesh.cells.empty()
                ? ""
                : " in " + plural(static_cast<double>(o.mesh.cells.size()), "cell", "cells")) +
           " drawn";
    if (o.gaussian)
      s += ", a Gaussian through " +
           plural(static_cast<double>(o.gaussian->keys().size()), "key", "keys");
    else
      s += ", " + plural(static_cast<double>(o.motion.keys().size()), "key", "keys");
    if (!o.trails.empty())
      s += ", " + plural(static_cast<double>(o.trails.size()), "trail", "trails");
    if (!o.tour.index.empty()) {
      s += ", a guided tour by " + o.tour.index_name + ":";
      for (std::size_t m = 0; m < o.tour.index.size(); ++m)
        s += (m ? " →" : "") + (" " + number_text(o.tour.index[m], 4));
    }
    if (o.slice && o.slice->kind == ObjectSlice::Kind::kPlaneSlab)
      s += ", a slice tour drawing the points within " + number_text(o.slice->thickness, 4) +
           " of the projection plane";
    else if (o.slice)
      s += ", sliced by a hyperplane through " +
           plural(static_cast<double>(o.slice->path.keys().size()), "key", "keys");
    s += ")";
  }
  s += ". Estimated cost: " + format_count(cost.edges) + " edges a frame, " +
       format_count(cost.edge_draws) + " edge draws in all" +
       (cost.faces > 0 ? ", " + format_count(cost.faces) + " faces" : "") +
       (cost.trail_dots > 0 ? ", " + format_count(cost.trail_dots) + " trail dots" : "") +
       ", about " + format_bytes(cost.bytes) + " of memory to render one frame at a time (" +
       format_bytes(cost.memory.per_frame()) + " more for each further frame in flight), about " +
       number_text(cost.frame_seconds, 2) + " s of one core's time for the costliest frame.";
  return s;
}

}  // namespace ndr
