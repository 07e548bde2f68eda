// `ndrender render SCENE [-o DIR] [--frames A-B] [--shard I/N] [--list-frames] [--resume]
//                        [--format png|exr|svg|pdf] [--bits 8|16] [--gif] [--width W] [--height H]
//                        [--threads N] [-q]`
//
// Renders the scene's frames into DIR (default out/<scene name>/, created if missing) as
// DIR/frame_0000.png … (farm/frame_selection.h names them), through render_animation().
//   --frames / --shard   which frames (a shard renders every N-th of the range; without --shard a
//                        Slurm array task's environment picks it)
//   --list-frames        print "<frame> <path>" for each frame this run would render; render
//   nothing
//   --resume             skip frames whose file is already complete
//   --gif                afterwards, assemble DIR/preview.gif from every frame of the --frames
//   range
//                        (all shards' frames must be on disk)
//   -q                   no progress bar and no summary line
// Ctrl-C (SIGINT) or SIGTERM: the frames in flight are finished, no new frame is started, and the
// command exits with 130; a second signal kills at once (no finished frame is ever lost, and no
// partial frame file is left under a frame's name). Rerun with --resume to continue.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/message.h"
#include "cli/number_option.h"
#include "core/error.h"
#include "farm/frame_selection.h"
#include "render/frame_files.h"
#include "render/framebuffer.h"
#include "render/gif_preview.h"
#include "render/progress.h"
#include "render/render_animation.h"
#include "scene/scene_limits.h"
#include "scene/scene_loader.h"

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
  int width = 0;   // 0: the scene's
  int height = 0;  // 0: the scene's
  int threads = 0;
  bool list_frames = false;
  bool resume = false;
  bool gif = false;
  bool quiet = false;
};

// The interruption flag. A signal handler can only reach a global; a lock-free atomic<bool> is
// safe to set from one.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_interrupt(int) { g_interrupted.store(true); }

// Installs the handlers for the duration of a render; SA_RESETHAND makes a second signal fatal.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted = false;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

constexpr int kInterruptedExit = 130;  // 128 + SIGINT, the shell's convention

fs::path output_folder(const RenderCommandOptions& o, const Scene& scene) {
  const fs::path dir = output_folder_or_default(o.output, scene.name);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(dir.string(), "cannot create the output folder" +
                                        (ec ? ": " + ec.message() : std::string()));
  }
  if (::access(dir.c_str(), W_OK) != 0)
    throw OutputError(dir.string(), "the output folder is not writable");
  return dir;
}

int run_render(const RenderCommandOptions& o) {
  Scene scene = load_scene(o.scene);
  if (o.width > 0) scene.image.width = o.width;
  if (o.height > 0) scene.image.height = o.height;
  check_image_size(scene.image.width, scene.image.height,
                   o.width > 0 || o.height > 0 ? "--width/--height" : "image");

  RenderOptions options;
  options.format = parse_image_format(o.format);
  if (o.gif && (options.format == ImageFormat::kSvg || options.format == ImageFormat::kPdf)) {
    throw InputError("--gif: the GIF preview is assembled from PNG or EXR frames, not from " +
                     o.format + " frames; expected --format png or exr with --gif");
  }
  options.bits = o.bits;
  options.resume = o.resume;
  options.threads = o.threads;
  const int frame_count = scene.animation.frame_count;
  std::optional<FrameRange> range;
  if (!o.frames.empty()) range = parse_frame_range(o.frames, frame_count, "--frames");
  const std::optional<Shard> shard =
      o.shard.empty() ? shard_from_environment() : parse_shard(o.shard, "--shard");
  options.frames = select_frames(frame_count, range, shard);

  if (o.list_frames) {
    options.output_dir = output_folder_or_default(o.output, scene.name);
    for (int frame : frames_to_render(scene, options)) {
      std::printf("%d %s\n", frame, frame_file(scene, options, frame).c_str());
    }
    return 0;
  }
  const RenderThreads threads = plan_render_threads(scene, options);  // refuses what cannot fit
  if (threads.frames_in_flight < threads.wanted) {
    std::fprintf(stderr,
                 "ndrender: note: drawing %d frame%s at a time instead of %d, each on %d threads: "
                 "a frame needs about %s, and the memory limit is %s\n",
                 threads.frames_in_flight, threads.frames_in_flight == 1 ? "" : "s", threads.wanted,
                 threads.tile_threads, format_bytes(threads.frame_bytes).c_str(),
                 format_bytes(kMaxSceneBytes).c_str());
  }
  options.output_dir = output_folder(o, scene);

  const bool show_progress = !o.quiet && ::isatty(STDERR_FILENO);
  ProgressMeter meter(static_cast<int>(options.frames.size()));
  if (show_progress) {
    options.on_progress = [&meter](const RenderProgress& p) {
      meter.update(p.rendered, p.skipped, p.elapsed_seconds);
      std::fprintf(stderr, "\r%s", meter.line().c_str());
      std::fflush(stderr);
    };
  }
  RenderSummary summary;
  {
    InterruptGuard guard;
    options.cancel = &g_interrupted;
    summary = render_animation(scene, options);
  }
  if (show_progress && summary.rendered + summary.skipped > 0) std::fputc('\n', stderr);
  if (summary.cancelled) {
    print_message("ndrender: interrupted", std::to_string(summary.rendered) +
                                               " frames written to " + options.output_dir.string() +
                                               "; rerun with --resume to finish");
    return kInterruptedExit;
  }
  if (!o.quiet) {
    std::printf("rendered %d frames (%d already done) into %s in %.2f s\n", summary.rendered,
                summary.skipped, options.output_dir.c_str(), summary.seconds);
  }
  if (o.gif) {
    // Every frame of the range, not just this shard's: the preview shows the whole animation.
    std::vector<fs::path> files;
    std::vector<int> missing;
    for (int frame : select_frames(frame_count, range, std::nullopt)) {
      fs::path path = frame_file(scene, options, frame);
      std::error_code ec;
      if (fs::is_regular_file(path, ec)) {
        files.push_back(std::move(path));
      } else {
        missing.push_back(frame);
      }
    }
    if (!missing.empty()) {
      throw OutputError(gif_preview_path(options.output_dir).string(),
                        "cannot assemble the GIF preview: " + std::to_string(missing.size()) +
                            " frames of the range are not rendered yet (the first is frame " +
                            std::to_string(missing.front()) +
                            "); render them (all shards), then rerun with --resume --gif");
    }
    write_gif_preview(files, gif_preview_path(options.output_dir), scene.animation.fps);
    if (!o.quiet) std::printf("wrote %s\n", gif_preview_path(options.output_dir).c_str());
  }
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("render", "Render a scene's frames to PNG, EXR, SVG or PDF files");
  cmd->add_option("scene", options->scene, "Scene file (JSON, scenes/README.md)")->required();
  cmd->add_option("-o,--output", options->output, "Output folder (default: out/<scene name>/)");
  cmd->add_option("--frames", options->frames, "Frame range A-B, A- or A (inclusive, 0-based)");
  cmd->add_option("--shard", options->shard,
                  "Render shard I of N: frames I, I+N, … of the range (I/N)");
  cmd->add_flag("--list-frames", options->list_frames,
                "Print '<frame> <path>' for each frame to render; render nothing");
  cmd->add_flag("--resume", options->resume, "Skip frames whose file is already complete");
  cmd->add_option("--format", options->format, "Frame file format")
      ->check(CLI::IsMember({"png", "exr", "svg", "pdf"}))
      ->capture_default_str();
  add_integer_choice_option(*cmd, "--bits", options->bits, "PNG bits per channel", {8, 16});
  cmd->add_flag("--gif", options->gif, "Also assemble DIR/preview.gif from the frames on disk");
  add_image_size_options(*cmd, options->width, options->height);
  add_integer_option(*cmd, "--threads", options->threads, "Worker threads (default: every core)",
                     kNonNegativeIntegers)
      ->default_str("");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress bar and no summary");
  cmd->callback([options, &result] { result.exit_code = run_render(*options); });
}

}  // namespace ndr::cli
