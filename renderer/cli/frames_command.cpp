// `ndrender frames SCENE [-o DIR] [--frames A-B] [--shard I/N] [--format png|exr|svg|pdf]
//                        [--missing] [--check] [--clean] [--video FILE] [--width W] [--height H]
//                        [--pixel-scale K]`:
// what a shard of a farm render covers, and whether it is done.
//
//   (default)  one line per selected frame: "<frame> <path>", in frame order
//   --missing  only the selected frames whose file does not exist yet
//   --check    every selected frame must be complete as `render --resume` means it
//              (output/frame_files.h: it exists, decodes fully, and has the scene's size, or
//              --width/--height when the render overrode it); prints
//              "missing|invalid <frame> <path>[: why]" for each one that is not, and exits 1 if any
//              is (the farm's assembly job runs this before assembling); frame files in DIR
//              outside the animation (an earlier, longer render's) are listed as
//              "outside <path>" and also exit 1
//   --clean    remove temporary files (only; `render --clean` removes a whole earlier render) that
//              interrupted writers left beside the selected frames, beside the videos in DIR when
//              every frame is selected, and beside --video FILE (output/output_policy.h's
//              temporaries rule), printing each, and list nothing else unless --missing or --check
//              is given; only safe when no process is rendering those frames
//
// The selection is the render command's: --frames narrows the range, --shard (or a Slurm array
// task's environment) picks every N-th frame of it (output/frame_selection.h).
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/core/error.h>
#include <ndrender/core/image_limits.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/output/output_policy.h>
#include <ndrender/output/render_manifest.h>
#include <ndrender/scene/pixel_scale.h>
#include <ndrender/scene/scene_loader.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace ndr::cli {
namespace {

namespace fs = std::filesystem;

// The head of the command's summary lines on stderr (cli/message.h).
constexpr std::string_view kFramesHead = "ndrender frames";

struct FramesOptions {
  std::string scene;
  std::string output;          // empty: out/<scene name>, as for `render`
  std::string frames;          // empty: every frame
  std::string shard;           // empty: from SLURM_ARRAY_TASK_*, else the whole range
  std::string format = "png";  // the frame files' format, as given to `render --format`
  bool missing = false;
  bool check = false;
  bool clean = false;
  int width = 0;             // 0: the scene's (as for `render --width`)
  int height = 0;            // 0: the scene's
  double pixel_scale = 1.0;  // as given to render --pixel-scale
  std::string video;         // --clean also removes this video's temporaries
};

int run_frames(const FramesOptions& options) {
  Scene scene = load_scene(options.scene);
  if (options.width > 0) scene.image.width = options.width;
  if (options.height > 0) scene.image.height = options.height;
  apply_pixel_scale(scene, options.pixel_scale);  // as render --pixel-scale sizes the frames
  const int frame_count = scene.animation.frame_count;
  const fs::path dir = output_folder_or_default(options.output, scene.name);

  std::optional<FrameRange> range;
  if (!options.frames.empty()) range = parse_frame_range(options.frames, frame_count, "--frames");
  const std::optional<Shard> shard = options.shard.empty()
                                         ? shard_from_environment()
                                         : std::optional<Shard>(parse_shard(options.shard));
  const std::vector<int> frames = select_frames(frame_count, range, shard);
  // The render command names its files frame_path(DIR, frame, count, format).
  const std::string& extension = options.format;

  if (options.clean) {
    // The temporaries rule (output/output_policy.h): the selected frames', every video's in DIR
    // when the whole animation is selected, and --video FILE's.
    std::vector<fs::path> removed;
    std::error_code ec;
    if (fs::is_directory(dir, ec)) {
      removed = remove_stale_temporaries(dir, coverage_of(frames, frame_count));
    }
    if (!options.video.empty()) {
      const std::vector<fs::path> video = remove_temporaries_of(options.video);
      removed.insert(removed.end(), video.begin(), video.end());
    }
    for (const fs::path& temp : removed) {
      std::printf("removed stale temporary %s\n", shown(temp.string()).c_str());
    }
  }

  if (options.check) {
    // PNG frames at the manifest's bits when it records this format, else at 8 or 16.
    std::optional<RenderManifest> manifest;
    std::error_code ec;
    if (fs::is_directory(dir, ec)) manifest = read_manifest(dir);
    const int bits = manifest && manifest->format == extension ? manifest->bits : 0;
    const ExpectedFrame expected = expected_frame(scene, bits);
    int bad = 0;
    for (int f : frames) {
      const fs::path path = frame_path(dir, f, frame_count, extension);
      const FrameReport report = check_frame(path, expected);
      if (report.complete()) continue;
      ++bad;
      if (report.status == FrameStatus::kMissing) {
        std::printf("missing %d %s\n", f, shown(path.string()).c_str());
      } else {
        std::printf("invalid %d %s: %s\n", f, shown(path.string()).c_str(),
                    shown(report.describe()).c_str());
      }
    }
    // Frame files of an earlier, longer render: a glob or %04d would take them in.
    const std::vector<fs::path> outside = frames_outside(dir, frame_count);
    for (const fs::path& path : outside) std::printf("outside %s\n", shown(path.string()).c_str());
    if (!outside.empty()) {
      std::fflush(stdout);
      print_message(kFramesHead, std::to_string(outside.size()) + " frame files in " +
                                     dir.string() + " are outside the animation's frames 0-" +
                                     std::to_string(frame_count - 1) +
                                     " (an earlier, longer render's)");
    }
    if (bad > 0) {
      std::fflush(stdout);  // the list before the summary, also when both go to one pipe
      print_message(kFramesHead, std::to_string(bad) + " of " + std::to_string(frames.size()) +
                                     " selected frames in " + dir.string() +
                                     " are missing or invalid");
      return static_cast<int>(ExitCode::kDifferent);
    }
    if (!outside.empty()) return static_cast<int>(ExitCode::kDifferent);
    std::printf("%zu of %zu selected frames OK in %s\n", frames.size(), frames.size(),
                shown(dir.string()).c_str());
    return 0;
  }

  // --clean alone only cleans; with --missing it also lists.
  if (options.clean && !options.missing) return 0;
  for (int f : frames) {
    const fs::path path = frame_path(dir, f, frame_count, extension);
    std::error_code ec;
    if (options.missing && fs::exists(path, ec)) continue;
    std::printf("%d %s\n", f, shown(path.string()).c_str());
  }
  return 0;
}

}  // namespace

void add_frames_command(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<FramesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "frames",
      "List the frames (number and output path) that a shard renders, or check that they are done");
  cmd->add_option("scene", options->scene, "Scene file (JSON)")->required();
  cmd->add_option("-o,--output", options->output,
                  "Output folder of the render (default: out/<scene name>)");
  cmd->add_option("--frames", options->frames, "Only frames A-B (inclusive), A- (to the end) or A");
  cmd->add_option(
      "--shard", options->shard,
      "Shard I/N: frames I, I+N, I+2N, ... of the range (default: from SLURM_ARRAY_TASK_ID/COUNT)");
  cmd->add_option("--format", options->format, "Format of the frame files (as for render --format)")
      ->check(CLI::IsMember(frame_format_names()))
      ->capture_default_str();
  add_image_size_options(*cmd, options->width, options->height,
                         "If render --width/--height overrode the scene's: the frames' image");
  add_real_option(*cmd, "--pixel-scale", options->pixel_scale,
                  "If render had --pixel-scale K: the frames are K times the size",
                  {kMinPixelScale, kMaxPixelScale});
  cmd->add_flag("--missing", options->missing,
                "List only the frames whose file does not exist yet");
  cmd->add_flag("--check", options->check,
                "Check every selected frame exists, decodes fully and has the scene's size (what "
                "render --resume trusts); exit 1 naming any that do not");
  cmd->add_flag("--clean", options->clean,
                "Remove temporary files left by interrupted writers of the selected frames, and "
                "with every frame selected of the videos in the folder (only when nothing renders "
                "them)");
  cmd->add_option("--video", options->video,
                  "With --clean: also remove the temporaries an interrupted writer left of FILE "
                  "(render --video FILE)");
  cmd->callback([options, &result] { result.exit_code = run_frames(*options); });
}

}  // namespace ndr::cli
