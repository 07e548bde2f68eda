#include <ndrender/core/parallel_for.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/render/render_animation.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/vector/vector_frame_writer.h>

#include <chrono>
#include <mutex>
#include <optional>

namespace ndr {

namespace fs = std::filesystem;

fs::path frame_file(const Scene& scene, const RenderOptions& options, int frame) {
  return frame_path(options.output_dir, frame, scene.animation.frame_count,
                    extension_of(options.format));
}

std::vector<int> frames_to_render(const Scene& scene, const RenderOptions& options) {
  if (!options.resume) return options.frames;
  std::vector<int> out;
  for (int frame : options.frames) {
    if (!frame_is_complete(frame_file(scene, options, frame),
                           expected_frame(scene, options.bits))) {
      out.push_back(frame);
    }
  }
  return out;
}

RenderThreads plan_render_threads(const Scene& scene, const RenderOptions& options) {
  RenderThreads plan;
  plan.wanted = parallel_workers(options.frames.size(), options.threads);
  const bool depth = options.format == ImageFormat::kExr;
  plan.frames_in_flight = std::min(plan.wanted, frames_in_flight_that_fit(scene, depth));
  plan.frame_bytes = estimate_cost(scene, depth).memory.per_frame();
  // Threads left over, when there are fewer frames in flight than threads, draw each frame's
  // tiles.
  const int threads = options.threads > 0 ? options.threads : hardware_threads();
  plan.tile_threads = std::max(1, threads / plan.frames_in_flight);
  return plan;
}

namespace {

using Clock = std::chrono::steady_clock;

// One frame thread's own buffers, reused from frame to frame.
struct FrameSlot {
  FrameWorkspace workspace;  // geometry and draw list
  Framebuffer framebuffer;
};

// The frames done so far, reported to options.on_progress (never concurrently).
class FrameTally {
 public:
  explicit FrameTally(const RenderOptions& options) : options_(options) {}

  void add(bool skipped) {
    std::lock_guard lock(mutex_);
    (skipped ? summary_.skipped : summary_.rendered)++;
    if (options_.on_progress) {
      options_.on_progress({summary_.rendered, summary_.skipped,
                            static_cast<int>(options_.frames.size()), seconds()});
    }
  }

  RenderSummary summary() const {
    RenderSummary s = summary_;
    s.cancelled = s.rendered + s.skipped < static_cast<int>(options_.frames.size());
    s.seconds = seconds();
    return s;
  }

 private:
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  const RenderOptions& options_;
  const Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
  RenderSummary summary_;
};

}  // namespace

RenderSummary render_animation(const Scene& scene, const RenderOptions& options) {
  FrameTally tally(options);
  const RenderThreads threads = plan_render_threads(scene, options);
  // Chain, framing and trails: fixed for the whole animation; the framing's fit on every thread.
  FramingOptions framing_options;
  framing_options.threads = options.threads;
  const FrameRenderer renderer(scene, framing_options);
  const FrameFileOptions file_options{options.format, options.bits,
                                      scene.image.background_alpha < 1.0f, options.dpi,
                                      options.png_compression};
  const bool with_depth = options.format == ImageFormat::kExr;
  const std::optional<VectorFormat> vector = vector_format(options.format);
  std::vector<FrameSlot> slots(static_cast<std::size_t>(threads.frames_in_flight));
  const ExpectedFrame expected = expected_frame(scene, options.bits);
  auto render_frame = [&](std::size_t i, int worker) {
    const int frame = options.frames[i];
    const fs::path path = frame_file(scene, options, frame);
    const bool done = options.resume && frame_is_complete(path, expected);
    if (!done && vector) {
      // pose at t → view → projection chain → framing → the draw list, stroked by cairo
      write_vector_frame(renderer.items(), frame,
                         slots[static_cast<std::size_t>(worker)].workspace.list, path, *vector);
    } else if (!done) {
      FrameSlot& slot = slots[static_cast<std::size_t>(worker)];
      // pose at t → view → projection chain → framing → rasteriser
      renderer.render(frame, slot.workspace, slot.framebuffer, with_depth, threads.tile_threads);
      if (options.write_files) write_frame(slot.framebuffer, path, file_options);  // atomic
      if (options.on_frame) options.on_frame(i, slot.framebuffer);
    }
    tally.add(done);
  };
  parallel_for(options.frames.size(), threads.frames_in_flight, options.cancel, render_frame);
  return tally.summary();
}

}  // namespace ndr
