#include <ndrender/core/error.h>
#include <ndrender/core/srgb.h>
#include <ndrender/encode/video_encoder.h>
#include <ndrender/encode/video_pixels.h>
#include <ndrender/render/frame_sequencer.h>
#include <ndrender/render/render_video.h>

#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace ndr {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

VideoStream video_stream(const Scene& scene) {
  VideoStream s;
  s.width = scene.image.width;
  s.height = scene.image.height;
  s.fps = scene.animation.fps;
  s.alpha = scene.image.background_alpha < 1.0f;
  s.background[0] = srgb_encode(scene.image.background.r);
  s.background[1] = srgb_encode(scene.image.background.g);
  s.background[2] = srgb_encode(scene.image.background.b);
  return s;
}

RenderSummary render_video(const Scene& scene, RenderOptions options, const VideoOutput& video) {
  NDR_DCHECK(!options.resume);
  const Clock::time_point start = Clock::now();
  const std::size_t count = options.frames.size();
  VideoEncoder encoder(video.ffmpeg, video.file, video.settings, video_stream(scene));
  const RenderThreads threads = plan_render_threads(scene, options);
  FrameSequencer sequencer(count, static_cast<std::size_t>(threads.frames_in_flight) + 2);

  // The encoder thread: frames in order into ffmpeg; its failure stops the render.
  std::exception_ptr encoder_error;
  const auto on_progress = options.on_progress;
  const std::atomic<bool>* cancel = options.cancel;
  std::thread writer([&] {
    try {
      int sent = 0;
      while (auto pixels = sequencer.take()) {
        if (!encoder.write_frame(pixels->data(), cancel)) {
          sequencer.abort();  // interrupted while ffmpeg was not reading: stop here
          return;
        }
        ++sent;
        if (on_progress) on_progress({sent, 0, static_cast<int>(count), seconds_since(start)});
      }
    } catch (...) {
      encoder_error = std::current_exception();
      sequencer.abort();
    }
  });

  const LinearRgb background = scene.image.background;
  const VideoFormat format = video.settings.format;
  options.on_progress = nullptr;  // progress comes from the encoder thread
  options.on_frame = [&](std::size_t index, const Framebuffer& framebuffer) {
    FrameSequencer::Pixels pixels;
    video_pixels(framebuffer, format, background, pixels);
    // put() fails only after the encoder failed (stop this render with that error) or gave up
    // on an interrupt (the render is stopping anyway).
    if (!sequencer.put(index, std::move(pixels))) {
      if (cancel && cancel->load()) return;
      throw OutputError(video.file.string(), "");
    }
  };
  RenderSummary summary;
  try {
    summary = render_animation(scene, options);
  } catch (...) {
    sequencer.close();
    writer.join();
    if (encoder_error) std::rethrow_exception(encoder_error);
    throw;
  }
  sequencer.close();
  writer.join();
  if (encoder_error) std::rethrow_exception(encoder_error);
  if (summary.cancelled || sequencer.taken() < count) {
    summary.cancelled = true;
    return summary;  // the encoder's destructor kills ffmpeg and removes the temporary
  }
  if (video.finishing) video.finishing();
  if (!encoder.finish(cancel)) summary.cancelled = true;  // interrupted while finishing
  summary.seconds = seconds_since(start);
  return summary;
}

RenderSummary assemble_video(const Scene& scene, const std::vector<fs::path>& files,
                             const VideoOutput& video, const std::atomic<bool>* cancel,
                             const std::function<void(const RenderProgress&)>& on_progress) {
  const Clock::time_point start = Clock::now();
  VideoEncoder encoder(video.ffmpeg, video.file, video.settings, video_stream(scene));
  RenderSummary summary;
  std::vector<std::uint8_t> pixels;
  for (const fs::path& file : files) {
    if (cancel && cancel->load()) {
      summary.cancelled = true;
      return summary;
    }
    const Framebuffer framebuffer = read_frame_file(file, scene.image.width, scene.image.height);
    video_pixels(framebuffer, video.settings.format, scene.image.background, pixels);
    if (!encoder.write_frame(pixels.data(), cancel)) {
      summary.cancelled = true;
      return summary;
    }
    ++summary.rendered;
    if (on_progress) {
      on_progress({summary.rendered, 0, static_cast<int>(files.size()), seconds_since(start)});
    }
  }
  if (video.finishing) video.finishing();
  if (!encoder.finish(cancel)) summary.cancelled = true;  // interrupted while finishing
  summary.seconds = seconds_since(start);
  return summary;
}

}  // namespace ndr
