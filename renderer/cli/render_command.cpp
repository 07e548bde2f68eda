// `ndrender render SCENE`: every option is listed by `ndrender render --help` (and in README,
// Commands); the ones that decide where frames go and which are rendered:
//
// Renders the scene's frames into DIR (default out/<scene name>/, created if missing) as
// DIR/frame_0000.png … (output/frame_selection.h names them), through render_animation().
//   --frames / --shard   which frames (a shard renders every N-th of the range; without --shard a
//                        Slurm array task's environment picks it)
//   --list-frames        print "<frame> <path>" for each frame this run would render, and render
//                        nothing
//   --resume             skip frames whose file is already complete; the folder's manifest
//                        (DIR/ndrender.json, output/render_manifest.h) must describe this render
//                        (else exit 2); without one, every frame is rendered again (a warning)
//   --clean              first remove what the manifest records as an earlier render's own (only
//                        the frames this run covers) and temporaries; without a manifest only
//                        temporaries (the folder's rules, for Python's render_to too:
//                        output/output_policy.h)
//   --gif                afterwards, assemble DIR/preview.gif from every frame of the --frames
//                        range (all shards' frames must be on disk)
//   --video FILE         a video of the frames (render/render_video.h, video_format.h): streamed
//                        to ffmpeg as they render, with no frame files unless -o is given too;
//                        with --resume, made from the frame files on disk (every frame of the
//                        --frames range must be there: a farm's shards render them first)
//   -q                   no progress bar and no summary line
// Ctrl-C (SIGINT) or SIGTERM, at any stage: the frames in flight are finished, no new frame is
// started, a video being encoded or finished is abandoned (ffmpeg killed and reaped, its
// temporary removed), and the command exits with 130 ("wrote …" is never printed); a second
// signal kills at once, ffmpeg with it (no finished frame is ever lost, and no partial file is
// left under an output's name). Rerun with --resume to continue.
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/cli/scene_warnings.h>
#include <ndrender/core/error.h>
#include <ndrender/core/image_limits.h>
#include <ndrender/core/interrupt_cleanup.h>
#include <ndrender/core/output_folder.h>
#include <ndrender/encode/gif_preview.h>
#include <ndrender/encode/video_encoder.h>
#include <ndrender/encode/video_format.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/output/output_policy.h>
#include <ndrender/output/progress.h>
#include <ndrender/output/still_file.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/render/render_animation.h>
#include <ndrender/render/render_video.h>
#include <ndrender/scene/pixel_scale.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/vector/vector_frame_writer.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace ndr::cli {
namespace {

namespace fs = std::filesystem;

struct RenderCommandOptions {
  std::string scene;
  std::string output;
  std::string frames;
  std::string shard;
  std::string format = "png";
  int bits = 8;
  std::string png_compression = "fast";
  int width = 0;   // 0: the scene's
  int height = 0;  // 0: the scene's
  int threads = 0;
  bool list_frames = false;
  bool resume = false;
  bool gif = false;
  bool quiet = false;
  bool clean = false;
  std::string frame;         // --frame N: one frame (a still with -o FILE.png)
  double pixel_scale = 1.0;  // --pixel-scale K
  double dpi = 0;            // --dpi D; 0: 300 for a still, none for frames
  std::string video;         // --video FILE
  int quality = -1;          // -1: the format's default CRF
  std::string preset = "medium";
  GifSettings gif_settings;
};

// The interruption flag. A signal handler can only reach a global; a lock-free atomic<bool> is
// safe to set from one.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

// The first signal asks the render to stop; a second one ends the process at once, by that
// signal, after killing ffmpeg and removing the video's temporary (core/interrupt_cleanup.h).
extern "C" void on_interrupt(int signal_number) {
  if (!g_interrupted.exchange(true)) return;
  run_interrupt_cleanup();
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

// Installs the handlers for the duration of a render command, loading included. Guards nest: only
// the outermost clears the flag and restores the handlers, so an interrupt while the scene loads
// is still seen by the render after it.
class InterruptGuard {
 public:
  InterruptGuard() {
    if (depth_++ > 0) return;
    g_interrupted = false;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptGuard() {
    if (--depth_ > 0) return;
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  static inline int depth_ = 0;  // the command's thread alone makes guards
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

constexpr int kInterruptedExit = 130;  // 128 + SIGINT, the shell's convention

// --video's settings from the options; throws InputError.
VideoSettings video_settings(const RenderCommandOptions& o) {
  VideoSettings settings;
  settings.format = parse_video_format(o.video);
  if (o.quality >= 0) settings.quality = o.quality;
  settings.preset = parse_encoder_preset(o.preset);
  settings.gif = o.gif_settings;
  check_video_settings(settings);
  return settings;
}

// The folder a file (a video, a still) goes into, created if missing (as -o's folder is), and
// the file's name, checked before any work: not a folder, FIFO or device (core/output_folder.h).
void prepare_output_file(const fs::path& file, const std::string& what) {
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  try {
    make_output_folder(dir, what + "'s folder");
  } catch (const OutputError& e) {
    throw OutputError(file.string(), e.message());
  }
  check_output_target(file, what);
}

// Every frame file of the animation's range (all shards'), or OutputError naming the first
// missing one and what to do (`rerun`: the flags that finish the job once they are rendered).
std::vector<fs::path> frames_on_disk(const Scene& scene, const RenderOptions& options,
                                     const std::optional<FrameRange>& range,
                                     const std::string& what, const fs::path& target,
                                     const std::string& rerun) {
  std::vector<fs::path> files;
  std::vector<int> missing;
  for (int frame : select_frames(scene.animation.frame_count, range, std::nullopt)) {
    fs::path path = frame_file(scene, options, frame);
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) {
      files.push_back(std::move(path));
    } else {
      missing.push_back(frame);
    }
  }
  if (!missing.empty()) {
    throw OutputError(target.string(),
                      "cannot assemble the " + what + ": " + std::to_string(missing.size()) +
                          " frames of the range are not rendered yet (the first is frame " +
                          std::to_string(missing.front()) +
                          "); render them (all shards), then rerun with " + rerun);
  }
  return files;
}

// What --clean removed beside a video (its temporaries), on stdout unless -q.
void report_removed(const std::vector<fs::path>& removed, const RenderCommandOptions& o) {
  if (o.quiet || removed.empty()) return;
  std::printf("removed %zu stale temporary files of %s\n", removed.size(), shown(o.video).c_str());
}

// The output folder, claimed for this render (output/output_policy.h): options.output_dir and
// options.resume as the policy decides, its notes printed (the files --clean removed on stdout,
// warnings on stderr).
void claim_folder(const Scene& scene, RenderOptions& options, const RenderCommandOptions& o) {
  OutputRequest request;
  request.folder = o.output;
  request.format = options.format;
  request.bits = options.bits;
  request.pixel_scale = o.pixel_scale;
  request.dpi = options.dpi;
  request.frames = coverage_of(options.frames, scene.animation.frame_count);
  request.resume = o.resume;
  request.clean = o.clean;
  const ClaimedOutput claimed = claim_output_folder(scene, request);
  if (!o.quiet && !claimed.removed.empty()) {
    std::printf("removed %zu files of an earlier render from %s\n", claimed.removed.size(),
                shown(claimed.dir.string()).c_str());
  }
  for (const std::string& warning : claimed.warnings) print_warning(warning);
  options.output_dir = claimed.dir;
  options.resume = claimed.resume;
}

// -o FILE.png|.exr|.tif with one frame: that frame as one file (output/still_file.h), with a
// resolution (--dpi, default 300) in PNG and TIFF.
int run_still(const Scene& scene, RenderOptions options, const RenderCommandOptions& o) {
  const fs::path target = o.output;
  const int frame = options.frames.front();
  if (o.list_frames) {
    std::printf("%d %s\n", frame, shown(target.string()).c_str());
    return 0;
  }
  if (!o.video.empty() || o.gif) {
    throw InputError("-o " + printable(target.string()) +
                     " is one still; --video and --gif need a folder of frames (-o DIR) or none");
  }
  options.format = *still_format_for(target);
  if (const std::optional<VectorFormat> vector = vector_format(options.format)) {
    prepare_output_file(target, "the still");
    FramingOptions framing_options;
    framing_options.threads = options.threads;
    const FrameRenderer renderer(scene, framing_options);
    FrameWorkspace workspace;
    write_vector_frame(renderer.items(), frame, workspace.list, target,
                       *vector);  // atomic: temp file + rename
    if (!o.quiet) {
      std::printf("wrote %s (frame %d, %d×%d px)\n", shown(target.string()).c_str(), frame,
                  scene.image.width, scene.image.height);
    }
    return 0;
  }
  // A still records 300 dpi unless --dpi says otherwise.
  const double dpi = o.dpi > 0 ? o.dpi : kDefaultStillDpi;
  FrameFileOptions file_options{options.format, o.bits, scene.image.background_alpha < 1.0f, dpi};
  if (options.format == ImageFormat::kExr) file_options.dpi = 0;
  file_options.png_compression = options.png_compression;
  prepare_output_file(target, "the still");
  options.resume = false;
  options.write_files = false;
  options.on_frame = [&](std::size_t, const Framebuffer& framebuffer) {
    write_frame(framebuffer, target, file_options);  // atomic: temp file + rename
  };
  RenderSummary summary;
  {
    InterruptGuard guard;
    options.cancel = &g_interrupted;
    summary = render_animation(scene, options);
  }
  if (summary.cancelled) {
    print_message(kInterruptedHead, "no still written");
    return kInterruptedExit;
  }
  if (!o.quiet) {
    std::printf("wrote %s (frame %d, %d×%d", shown(target.string()).c_str(), frame,
                scene.image.width, scene.image.height);
    if (file_options.dpi > 0) std::printf(", %g dpi", file_options.dpi);
    std::printf(") in %.2f s\n", summary.seconds);
  }
  return 0;
}

// The scene at the size the options ask for (--width, --height, --pixel-scale), its warnings
// printed.
Scene load_render_scene(const RenderCommandOptions& o) {
  Scene scene = load_scene(o.scene, o.threads);
  if (o.width > 0) scene.image.width = o.width;
  if (o.height > 0) scene.image.height = o.height;
  apply_pixel_scale(scene, o.pixel_scale);  // sizes in pixels ×K (scene/pixel_scale.h)
  check_image_size(scene.image.width, scene.image.height,
                   o.pixel_scale != 1.0          ? "--pixel-scale"
                   : o.width > 0 || o.height > 0 ? "--width/--height"
                                                 : "the image");
  print_scene_warnings(scene, o.threads);  // at the size drawn: the slow-frame estimate uses it
  return scene;
}

// The frame file options (format, bits, …; no frames yet); throws InputError for a format that
// --gif or --video cannot use.
RenderOptions render_options(const RenderCommandOptions& o) {
  RenderOptions options;
  options.format = parse_image_format(o.format);
  if (o.gif && (options.format == ImageFormat::kSvg || options.format == ImageFormat::kPdf)) {
    throw InputError("--gif: the GIF preview is assembled from PNG or EXR frames, not from " +
                     o.format + " frames; expected --format png or exr with --gif");
  }
  if (!o.video.empty() && vector_format(options.format)) {
    throw InputError("--video: a video is encoded from raster frames, not from " + o.format +
                     " frames; expected --format png or exr with --video");
  }
  options.bits = o.bits;
  options.dpi = o.dpi;
  options.png_compression =
      o.png_compression == "small" ? PngCompressionMode::kSmall : PngCompressionMode::kFast;
  options.resume = o.resume;
  options.threads = o.threads;
  return options;
}

// The frames asked for: the range of --frames or --frame, and the shard (--shard, or a Slurm
// array task's), with the frames they select (output/frame_selection.h).
struct FrameChoice {
  std::optional<FrameRange> range;
  std::optional<Shard> shard;
  std::vector<int> frames;
};

FrameChoice choose_frames(const RenderCommandOptions& o, int frame_count) {
  FrameChoice choice;
  if (!o.frame.empty() && !o.frames.empty()) {
    throw InputError("--frame and --frames are both given; expected one of them");
  }
  if (!o.frames.empty()) choice.range = parse_frame_range(o.frames, frame_count, "--frames");
  if (!o.frame.empty()) {
    choice.range = parse_frame_range(o.frame, frame_count, "--frame");
    if (choice.range->first != choice.range->last) {
      throw InputError("--frame is " + printable(o.frame) +
                       "; expected one frame number (--frames " + "takes a range)");
    }
  }
  choice.shard = o.shard.empty() ? shard_from_environment() : parse_shard(o.shard, "--shard");
  choice.frames = select_frames(frame_count, choice.range, choice.shard);
  return choice;
}

// --video's output, checked before any work: its settings against the scene (exit 2), ffmpeg
// (exit 3 naming the package), its folder (created) and its name (not a folder); nullopt without
// --video.
std::optional<VideoOutput> video_output(const RenderCommandOptions& o, const Scene& scene,
                                        const std::optional<Shard>& shard) {
  if (o.video.empty()) return std::nullopt;
  VideoOutput video;
  video.file = o.video;
  video.settings = video_settings(o);
  if (!o.resume && shard && shard->count > 1) {
    throw InputError("--video with shard " + std::to_string(shard->index) + "/" +
                     std::to_string(shard->count) +
                     ": a shard renders part of the animation only; render the shards' frames "
                     "with -o DIR, then make the video with --resume --video");
  }
  const VideoStream stream = video_stream(scene);
  check_video_stream(video.settings, stream);
  if (o.list_frames) return video;
  video.ffmpeg = require_ffmpeg();
  prepare_output_file(video.file, "the video");
  if (video.settings.format == VideoFormat::kGif && gif_frame_step(stream.fps) > 1 && !o.quiet) {
    print_note(gif_rate_note(stream.fps));
  }
  return video;
}

// -o NAME for one frame whose extension is an image format ndrender does not write (.jpg, …):
// a mistake, not a folder of that name (output/still_file.h).
void refuse_unsupported_still(const RenderCommandOptions& o, std::size_t frames_selected) {
  if (o.output.empty() || frames_selected != 1) return;
  if (const std::optional<std::string> problem = unsupported_still_problem(o.output)) {
    throw InputError("-o " + printable(o.output) + ": " + *problem);
  }
}

// --list-frames: "<frame> <path>" for each frame the run would render.
int list_frames(const Scene& scene, RenderOptions options, const RenderCommandOptions& o) {
  options.output_dir = output_folder_or_default(o.output, scene.name);
  for (int frame : frames_to_render(scene, options)) {
    std::printf("%d %s\n", frame, shown(frame_file(scene, options, frame).string()).c_str());
  }
  return 0;
}

// The memory limit's effect on the threads, when it has one.
void note_threads(const RenderThreads& threads) {
  if (threads.frames_in_flight >= threads.wanted) return;
  print_note("drawing " + std::to_string(threads.frames_in_flight) + " frame" +
             (threads.frames_in_flight == 1 ? "" : "s") + " at a time instead of " +
             std::to_string(threads.wanted) + ", each on " + std::to_string(threads.tile_threads) +
             " threads: a frame needs about " + format_bytes(threads.frame_bytes) +
             ", and the memory limit is " + format_bytes(kMaxSceneBytes));
}

// A progress meter's line on stderr, over the one before (the terminal's progress bar).
void draw_progress_line(const ProgressMeter& meter, const char* suffix = "") {
  std::fprintf(stderr, "\r%s%s", meter.line().c_str(), suffix);
  std::fflush(stderr);
}

// The frames rendered into files, or streamed into the video (`stream`), with the progress bar
// when `show_progress`; interruptible by SIGINT and SIGTERM.
RenderSummary render_frames(const Scene& scene, RenderOptions options,
                            std::optional<VideoOutput> video, bool stream, bool show_progress) {
  ProgressMeter meter(static_cast<int>(options.frames.size()));
  if (show_progress) {
    options.on_progress = [&meter](const RenderProgress& p) {
      meter.update(p.rendered, p.skipped, p.elapsed_seconds);
      draw_progress_line(meter);
    };
    if (video) video->finishing = [&meter] { draw_progress_line(meter, "  finishing the video"); };
  }
  RenderSummary summary;
  {
    InterruptGuard guard;
    options.cancel = &g_interrupted;
    summary = stream ? render_video(scene, options, *video) : render_animation(scene, options);
  }
  if (show_progress && summary.rendered + summary.skipped > 0) std::fputc('\n', stderr);
  return summary;
}

// What the render did: the interruption (exit 130) or, without -q, the summary line.
int report_render(const RenderSummary& summary, const RenderOptions& options,
                  const std::optional<VideoOutput>& video, bool stream,
                  const RenderCommandOptions& o) {
  if (summary.cancelled) {
    print_message(kInterruptedHead, options.write_files
                                        ? std::to_string(summary.rendered) + " frames written to " +
                                              options.output_dir.string() +
                                              "; rerun with --resume to finish"
                                        : "no video written");
    return kInterruptedExit;
  }
  if (o.quiet) return 0;
  if (stream) {
    std::printf(
        "wrote %s (%d frames%s) in %.2f s\n", shown(video->file.string()).c_str(), summary.rendered,
        options.write_files ? (", also as frames in " + shown(options.output_dir.string())).c_str()
                            : "",
        summary.seconds);
  } else {
    std::printf("rendered %d frames (%d already done) into %s in %.2f s\n", summary.rendered,
                summary.skipped, shown(options.output_dir.string()).c_str(), summary.seconds);
  }
  return 0;
}

// --resume --video: the video from every frame of the range on disk (not just this shard's).
int assemble_video_from_frames(const Scene& scene, const RenderOptions& options,
                               const std::optional<FrameRange>& range, VideoOutput video,
                               bool show_progress, const RenderCommandOptions& o) {
  const std::vector<fs::path> files =
      frames_on_disk(scene, options, range, "video", video.file, "--resume");
  ProgressMeter meter(static_cast<int>(files.size()));
  std::function<void(const RenderProgress&)> progress;
  if (show_progress) {
    progress = [&meter](const RenderProgress& p) {
      meter.update(p.rendered, 0, p.elapsed_seconds);
      draw_progress_line(meter);
    };
    video.finishing = [&meter] { draw_progress_line(meter, "  finishing the video"); };
  }
  RenderSummary assembled;
  {
    InterruptGuard guard;
    assembled = assemble_video(scene, files, video, &g_interrupted, progress);
  }
  if (show_progress) std::fputc('\n', stderr);
  if (assembled.cancelled) {
    print_message(kInterruptedHead, "no video written");
    return kInterruptedExit;
  }
  if (!o.quiet) {
    std::printf("wrote %s (%d frames from %s) in %.2f s\n", shown(video.file.string()).c_str(),
                assembled.rendered, shown(options.output_dir.string()).c_str(), assembled.seconds);
  }
  return 0;
}

// --gif: DIR/preview.gif from every frame of the range on disk (the whole animation, not just
// this shard's).
void write_gif(const Scene& scene, const RenderOptions& options,
               const std::optional<FrameRange>& range, const RenderCommandOptions& o) {
  const fs::path target = gif_preview_path(options.output_dir);
  const std::vector<fs::path> files =
      frames_on_disk(scene, options, range, "GIF preview", target, "--resume --gif");
  const double fps = scene.animation.fps;
  if (gif_frame_step(fps) > 1 && !o.quiet) print_note(gif_rate_note(fps, "--gif"));
  write_gif_preview(files, target, fps);
  if (!o.quiet) std::printf("wrote %s\n", shown(target.string()).c_str());
}

int run_render(const RenderCommandOptions& o) {
  InterruptGuard guard;  // from the start: a Ctrl-C while the scene loads stops before any work
  const Scene scene = load_render_scene(o);
  if (g_interrupted) {
    print_message(kInterruptedHead, "nothing rendered");
    return kInterruptedExit;
  }
  RenderOptions options = render_options(o);
  const FrameChoice choice = choose_frames(o, scene.animation.frame_count);
  options.frames = choice.frames;
  if (!o.output.empty() && is_still_output(o.output, options.frames.size())) {
    return run_still(scene, options, o);
  }
  refuse_unsupported_still(o, options.frames.size());
  const std::optional<VideoOutput> video = video_output(o, scene, choice.shard);
  if (o.list_frames) return list_frames(scene, options, o);
  const bool stream = video && !o.resume;  // straight to ffmpeg, frame files only with -o
  note_threads(plan_render_threads(scene, options));  // refuses what cannot fit
  options.write_files = !stream || !o.output.empty();
  if (options.write_files) claim_folder(scene, options, o);
  if (video && o.clean) report_removed(remove_temporaries_of(video->file), o);

  const bool show_progress = !o.quiet && ::isatty(STDERR_FILENO);
  const RenderSummary summary = render_frames(scene, options, video, stream, show_progress);
  if (const int exit = report_render(summary, options, video, stream, o); exit != 0) return exit;
  if (video && !stream) {
    const int exit =
        assemble_video_from_frames(scene, options, choice.range, *video, show_progress, o);
    if (exit != 0) return exit;
  }
  if (o.gif) write_gif(scene, options, choice.range, o);
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a scene's frames to " + frame_format_choices(true) + " files");
  cmd->add_option("scene", options->scene, "Scene file (JSON, scenes/README.md)")->required();
  cmd->add_option("-o,--output", options->output, "Output folder (default: out/<scene name>/)");
  cmd->add_option("--frames", options->frames, "Frame range A-B, A- or A (inclusive, 0-based)");
  cmd->add_option("--frame", options->frame,
                  "One frame N; with -o FILE.png|.exr|.tif|.tiff it is written as that one file");
  add_real_option(*cmd, "--pixel-scale", options->pixel_scale,
                  "Render at K times the size, every pixel size (edges, dots, trails) ×K too",
                  {kMinPixelScale, kMaxPixelScale});
  add_real_option(*cmd, "--dpi", options->dpi,
                  "Resolution recorded in PNG and TIFF files (default: 300 for a still, none for "
                  "frames)",
                  {kMinDpi, kMaxDpi})
      ->default_str("");
  cmd->add_option("--shard", options->shard,
                  "Render shard I of N: frames I, I+N, … of the range (I/N)");
  cmd->add_flag("--list-frames", options->list_frames,
                "Print '<frame> <path>' for each frame to render; render nothing");
  cmd->add_flag("--resume", options->resume,
                "Skip frames whose file is already complete (the folder's ndrender.json must "
                "describe this render; without one every frame is rendered again)");
  cmd->add_flag("--clean", options->clean,
                "First remove the frame files the folder's manifest records (only those of the "
                "frames this run renders), their temporaries and, for the whole animation, the "
                "manifest; without a manifest only temporaries; other files are kept (frames "
                "--clean removes temporaries only)");
  cmd->add_option("--format", options->format, "Frame file format")
      ->check(CLI::IsMember(frame_format_names()))
      ->capture_default_str();
  add_integer_choice_option(*cmd, "--bits", options->bits, "PNG bits per channel", {8, 16});
  cmd->add_option("--png-compression", options->png_compression,
                  "PNG data: fast (the line-art encoder) or small (filtered or not, whichever is "
                  "smaller, through libdeflate: 10-40x slower, files 0.6-0.97x of Pillow's)")
      ->check(CLI::IsMember({"fast", "small"}))
      ->capture_default_str();
  cmd->add_flag("--gif", options->gif, "Also assemble DIR/preview.gif from the frames on disk");
  add_image_size_options(*cmd, options->width, options->height);
  add_integer_option(*cmd, "--threads", options->threads, "Worker threads (default: every core)",
                     kNonNegativeIntegers)
      ->default_str("");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress bar and no summary");
  cmd->add_option("--video", options->video,
                  "Also write the animation as FILE.mp4 (H.264), .webm (VP9), .mov (ProRes 4444) "
                  "or .gif through ffmpeg; no frame files unless -o is given; with --resume, made "
                  "from the frames on disk");
  add_integer_option(*cmd, "--quality", options->quality,
                     "--video .mp4/.webm: CRF, lower is better (default: mp4 16, webm 30)", {0, 63})
      ->default_str("");
  cmd->add_option("--preset", options->preset,
                  "--video .mp4/.webm: encoder speed against file size")
      ->check(CLI::IsMember({"fast", "medium", "slow"}))
      ->capture_default_str();
  add_integer_option(*cmd, "--gif-width", options->gif_settings.width,
                     "--video .gif: width (height in ratio; default: the frames')",
                     {1, kMaxGifSide})
      ->default_str("");
  add_integer_option(*cmd, "--gif-colors", options->gif_settings.colors,
                     "--video .gif: colours in its one palette", {2, 256});
  cmd->add_option("--gif-dither", options->gif_settings.dither, "--video .gif: dithering")
      ->check(CLI::IsMember({"none", "bayer", "floyd_steinberg", "sierra2_4a"}))
      ->capture_default_str();
  add_integer_option(*cmd, "--gif-loops", options->gif_settings.loops,
                     "--video .gif: times it plays (0: forever)", {0, kMaxGifLoops});
  cmd->callback([options, &result] { result.exit_code = run_render(*options); });
}

}  // namespace ndr::cli
