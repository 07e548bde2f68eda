#include <ndrender/projection/eye_clearance.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/mesh_projection.h>
#include <ndrender/projection/projection_chain.h>
#include <ndrender/projection/view_transform.h>

#include <atomic>

namespace ndr {

namespace {
// Whether some vertex of `object` is behind an eye at `view`: the vertices projected as the frames
// project them (mesh_projection.h), on up to `threads` threads; once one is found, no new block
// starts.
bool any_vertex_behind(const ProjectionChain& chain, const AffineMap& view,
                       const Eigen::MatrixXd& vertices, int threads) {
  std::atomic<bool> behind{false};
  project_vertex_blocks(
      chain, view, vertices, threads,
      [&](std::size_t, Eigen::Index, const std::optional<ProjectedPoint>& p) {
        if (!p) behind.store(true, std::memory_order_relaxed);
      },
      &behind);
  return behind;
}
}  // namespace

EyeClearance check_eye_clearance(const Scene& scene, double work_budget, int threads) {
  FramingOptions options;
  options.work_budget = work_budget;
  const std::vector<int> frames = framing_sample_frames(scene, options);
  EyeClearance out = check_eye_clearance(scene, frames, threads);
  out.sampled = static_cast<int>(frames.size()) < scene.animation.frame_count;
  return out;
}

EyeClearance check_eye_clearance(const Scene& scene, const std::vector<int>& frames, int threads) {
  EyeClearance out;
  if (scene.camera.kind != ProjectionKind::kPerspective || scene.dim <= 2) return out;
  const ProjectionChain chain(scene.camera, scene.dim);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    EyeClearanceProblem problem{static_cast<int>(o), {}};
    std::size_t previous = frames.size();  // index of the last bad frame
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const AffineMap view = view_from_object(scene, object, frames[k]);
      if (!any_vertex_behind(chain, view, object.mesh.vertices, threads)) continue;
      if (previous + 1 == k && !problem.frames.empty())
        problem.frames.back().last = frames[k];
      else
        problem.frames.push_back({frames[k], frames[k]});
      previous = k;
    }
    if (!problem.frames.empty()) out.problems.push_back(std::move(problem));
  }
  return out;
}

std::vector<std::string> eye_clearance_messages(const Scene& scene, const EyeClearance& clearance) {
  std::vector<std::string> out;
  for (const EyeClearanceProblem& p : clearance.problems) {
    std::string ranges;
    int count = 0;
    for (const FrameSpan& r : p.frames) {
      if (++count > 8) {
        ranges += ", …";
        break;
      }
      ranges += (ranges.empty() ? "" : ", ") + std::to_string(r.first) +
                (r.last > r.first ? "–" + std::to_string(r.last) : "");
    }
    out.push_back(
        "object '" + printable(scene.objects[p.object].name) +
        "' has vertices behind an eye of the camera at frame" +
        (p.frames.size() > 1 || p.frames[0].last > p.frames[0].first ? "s " : " ") + ranges +
        (clearance.sampled ? " (of the frames checked, an even sample)" : "") +
        ": the eye is inside the object there, so its edges are clipped and glTF export refuses "
        "the scene; expected the camera's eye_distance above the object's reach from the "
        "camera (its radius plus its distance), or an orthographic camera");
  }
  return out;
}

}  // namespace ndr
