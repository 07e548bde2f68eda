#include "render/eye_clearance.h"

#include <algorithm>
#include <atomic>

#include "core/parallel_for.h"
#include "render/framing.h"
#include "render/projection_chain.h"
#include "render/view_transform.h"

namespace ndr {

namespace {
// Vertices per chunk of the parallel check, and the fewest chunks worth a second thread.
constexpr Eigen::Index kChunk = 4096;
constexpr std::size_t kParallelChunks = 4;

// Whether some vertex of `object` is behind an eye at `view`: chunks of vertices on up to
// `threads` threads, each vertex mapped and projected as one column (the same arithmetic on any
// thread); once one is found, no new chunk starts.
bool any_vertex_behind(const ProjectionChain& chain, const AffineMap& view,
                       const Eigen::MatrixXd& vertices, int threads) {
  const Eigen::Index count = vertices.cols();
  const std::size_t chunks = static_cast<std::size_t>((count + kChunk - 1) / kChunk);
  const int workers = chunks < kParallelChunks ? 1 : parallel_workers(chunks, threads);
  const Eigen::Index n = vertices.rows();
  std::vector<Eigen::VectorXd> ys(static_cast<std::size_t>(workers), Eigen::VectorXd(n));
  std::atomic<bool> behind{false};
  parallel_for(chunks, workers, &behind, [&](std::size_t c, int worker) {
    Eigen::VectorXd& y = ys[static_cast<std::size_t>(worker)];
    const Eigen::Index end = std::min(count, static_cast<Eigen::Index>(c + 1) * kChunk);
    for (Eigen::Index v = static_cast<Eigen::Index>(c) * kChunk; v < end; ++v) {
      y.noalias() = view.linear * vertices.col(v);  // AffineMap's A·v + c, without allocating
      y += view.offset;
      if (!chain.project_in_place(std::span<double>(y.data(), static_cast<std::size_t>(n)))) {
        behind = true;
        return;
      }
    }
  });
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
