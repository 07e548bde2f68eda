#pragma once
// render_video: an animation straight into a video file (video_format.h), and a video made from
// frame files already on disk.
//
//   render_animation (frames in parallel, options.frames in order)
//   → on each worker: framebuffer → raw pixels (video_pixels.h)
//   → FrameSequencer (a small reorder buffer: at most frames-in-flight + 2 finished frames wait)
//   → one encoder thread: frames in order into ffmpeg's pipe (video_encoder.h)
//   → ffmpeg finishes, the file is renamed into place
//
// No frame file is written unless options.write_files is set (then each frame goes to its file
// and to the video in the same pass). Progress (options.on_progress) counts frames handed to
// ffmpeg, so the bar covers the encoding; `finishing` is called once the last frame is in, while
// ffmpeg flushes its last frames and writes the index. Interrupted (options.cancel) at any stage,
// while ffmpeg finishes included, ffmpeg is killed, the video is not written (no partial file is
// left) and the summary says cancelled.

#include <ndrender/encode/video_format.h>
#include <ndrender/render/render_animation.h>

#include <filesystem>
#include <functional>
#include <vector>

namespace ndr {

struct VideoOutput {
  std::filesystem::path file;
  std::filesystem::path ffmpeg;  // require_ffmpeg()
  VideoSettings settings;
  std::function<void()> finishing;  // optional: the last frame went to ffmpeg
};

// options.resume must be false (a resumed render assembles from the files: assemble_video).
RenderSummary render_video(const Scene& scene, RenderOptions options, const VideoOutput& video);

// The frame files `files` (in order; each scene.image's size), read and fed to ffmpeg. Progress
// as for render_video (skipped = 0). Throws InputError naming a frame that cannot be read.
RenderSummary assemble_video(const Scene& scene, const std::vector<std::filesystem::path>& files,
                             const VideoOutput& video, const std::atomic<bool>* cancel,
                             const std::function<void(const RenderProgress&)>& on_progress);

// The stream settings for a scene: its size, fps, background (for mp4's pad) and alpha.
VideoStream video_stream(const Scene& scene);

}  // namespace ndr
