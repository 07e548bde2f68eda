#include "render/render_animation.h"

#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "render/frame_files.h"
#include "render/frame_renderer.h"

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
    if (!frame_is_complete(frame_file(scene, options, frame), scene.image.width,
                           scene.image.height)) {
      out.push_back(frame);
    }
  }
  return out;
}

RenderSummary render_animation(const Scene& scene, const RenderOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const FrameRenderer renderer(scene);  // chain, framing and trails: fixed for the whole animation
  const FrameFileOptions file_options{options.format, options.bits,
                                      scene.image.background_alpha < 1.0f};
  const bool with_depth = options.format == ImageFormat::kExr;

  RenderSummary summary;
  std::mutex mutex;  // guards summary, the progress callback and the first error
  std::exception_ptr error;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};

  // Frames in parallel; when there are fewer frames than threads, each frame's tiles too.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t wanted =
      options.threads > 0 ? static_cast<std::size_t>(options.threads) : cores;
  const int threads_per_frame = static_cast<int>(
      std::max<std::size_t>(1, wanted / std::max<std::size_t>(1, options.frames.size())));

  auto worker = [&] {
    FrameWorkspace workspace;  // this worker's geometry and draw list
    Framebuffer framebuffer;   // this worker's one framebuffer
    while (!stop.load() && !(options.cancel && options.cancel->load())) {
      const std::size_t i = next.fetch_add(1);
      if (i >= options.frames.size()) break;
      const int frame = options.frames[i];
      try {
        const fs::path path = frame_file(scene, options, frame);
        const bool done =
            options.resume && frame_is_complete(path, scene.image.width, scene.image.height);
        if (!done) {
          // pose → view → chain → framing → raster
          renderer.render(frame, workspace, framebuffer, with_depth, threads_per_frame);
          write_frame(framebuffer, path, file_options);  // atomic: temp file + rename
        }
        std::lock_guard lock(mutex);
        (done ? summary.skipped : summary.rendered)++;
        if (options.on_progress) {
          options.on_progress({summary.rendered, summary.skipped,
                               static_cast<int>(options.frames.size()),
                               std::chrono::duration<double>(Clock::now() - start).count()});
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };

  const std::size_t count = std::max<std::size_t>(1, std::min(wanted, options.frames.size()));
  if (count == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < count; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  summary.cancelled = summary.rendered + summary.skipped < static_cast<int>(options.frames.size());
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace ndr
