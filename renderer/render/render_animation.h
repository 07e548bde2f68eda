#pragma once
// render_animation: the whole pipeline, from a built scene to frame files on disk.
//
//   built scene
//   → FrameRenderer: projection chain, framing over the whole animation, trail paths   (once)
//   → for each selected frame, in parallel (parallel_for, core/parallel_for.h):
//       poses at t → world → view (camera) → projection chain → framing → rasterise
//       (trails, edges, vertex dots)                                 (FrameRenderer::render)
//       → write the frame file atomically                            (image_writer.h)
//
// Frames are independent: each frame thread owns one framebuffer and one workspace (with fewer
// frames in flight than threads, a frame's tiles are drawn on several threads as well), and a
// frame's pixels depend on nothing but the scene and its number, so the output is the same for
// any thread count, any frame order and any sharding (the framing is fitted over all frames, not
// the selected ones). How many frames are in flight at once is bounded by the memory model
// (scene_limits.h: each costs a framebuffer and its trail dots).
//
// Interruption: when *cancel becomes true (the render command sets it on SIGINT/SIGTERM), no new
// frame is started; frames in flight are finished and written. An exception in a frame stops the
// others the same way, and is rethrown once they have finished. Written frames are never
// removed; a frame that was not finished leaves no file (only AtomicFile's temporary, removed
// when its writer unwinds).

#include <ndrender/encode/image_writer.h>
#include <ndrender/scene/scene.h>

#include <atomic>
#include <filesystem>
#include <functional>
#include <vector>

namespace ndr {

struct RenderProgress {
  int rendered = 0;  // frames drawn and written so far
  int skipped = 0;   // frames found already done (--resume)
  int total = 0;     // frames selected
  double elapsed_seconds = 0;
};

struct RenderOptions {
  std::filesystem::path output_dir;  // must exist
  ImageFormat format = ImageFormat::kPng;
  int bits = 8;    // PNG: 8 or 16
  double dpi = 0;  // PNG: the resolution to record (image_writer.h); 0: none
  PngCompressionMode png_compression = PngCompressionMode::kFast;  // image_writer.h
  std::vector<int> frames;  // the frames to render (e.g. from select_frames), in order
  bool resume = false;      // skip frames whose file is complete (frame_is_complete)
  int threads = 0;          // 0: every core
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const RenderProgress&)> on_progress;  // after each frame; never concurrently
  // Streaming (render_video.h): write_files = false renders without writing frame files, and
  // on_frame(i, framebuffer) is called on the worker's thread for each rendered frame i (the
  // position in `frames`), after its file is written; it may block (a full reorder buffer).
  bool write_files = true;
  std::function<void(std::size_t index, const Framebuffer& framebuffer)> on_frame;
};

struct RenderSummary {
  int rendered = 0;
  int skipped = 0;
  bool cancelled = false;  // stopped early by *cancel; some selected frames were not rendered
  double seconds = 0;
};

// How a render spreads over threads (core/parallel_for.h): frames_in_flight frames at once, each
// with its own framebuffer, and each drawn on tile_threads threads. Without a memory limit that is
// min(threads, frames) frames; with fewer frames in flight than threads, the rest draw tiles.
struct RenderThreads {
  int wanted = 1;            // min(options.threads or every core, the frames selected)
  int frames_in_flight = 1;  // ≤ wanted: as many as fit the memory limit (scene_limits.h)
  int tile_threads = 1;
  double frame_bytes = 0;  // the memory of each frame in flight (scene_limits.h)
};
// Throws InputError when not even one frame in flight fits the memory limit.
RenderThreads plan_render_threads(const Scene& scene, const RenderOptions& options);

RenderSummary render_animation(const Scene& scene, const RenderOptions& options);

// The file of frame `frame` for these options (frame_path() with the format's extension).
std::filesystem::path frame_file(const Scene& scene, const RenderOptions& options, int frame);

// The frames of options.frames that a run would actually render: all of them, or with
// options.resume those whose file is not complete yet.
std::vector<int> frames_to_render(const Scene& scene, const RenderOptions& options);

}  // namespace ndr
