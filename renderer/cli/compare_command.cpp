// `ndrender compare REF_DIR SCENE|FRAMES_DIR [--fail T] [--fail-percent P] [--diff-dir D] [-q]`
//
// Golden-image regression tests for users' own scenes, with the code and the default tolerances
// of the project's golden tests (compare/image_compare.h, compare/frame_comparison.h).
// REF_DIR holds reference frames (frame_<number>.png|exr; any subset of the animation). The
// second argument is either a scene — then exactly those frames are rendered, in the references'
// format and bit depth, into a temporary folder — or a folder of frames compared by file name.
//
// Prints one line per frame that differs (and a summary unless -q), writes
// D/<frame>.diff.png (|actual − reference| × 8) for each, plus D/<frame>.actual.<ext> when it
// rendered the scene. Exit 0: every frame matches; 1: some differ (a size mismatch or a missing
// frame is a difference); 2: bad input (no reference frames, an unreadable image, a bad scene).
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/compare/frame_comparison.h>
#include <ndrender/compare/scene_comparison.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/core/input_file.h>
#include <ndrender/scene/scene_loader.h>
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace ndr::cli {
namespace {

namespace fs = std::filesystem;

struct CompareCommandOptions {
  std::string reference_dir;
  std::string candidate;  // a scene file or a folder of frames
  CompareTolerance tolerance;
  std::string diff_dir = "out/compare-diff";
  int threads = 0;
  bool quiet = false;
};

// A temporary folder that removes itself, made by mkdtemp (a fresh, unpredictable name, mode
// 0700), so nothing planted in the shared temporary folder is reused or followed.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::error_code ec;
    std::string name = (fs::temp_directory_path(ec) / "ndrender-compare-XXXXXX").string();
    if (ec || ::mkdtemp(name.data()) == nullptr) {
      throw OutputError(name, "cannot create a temporary folder for the rendered frames");
    }
    path_ = name;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

int run_compare(const CompareCommandOptions& o) {
  const fs::path reference_dir = o.reference_dir;
  const std::vector<fs::path> references = list_frame_files(reference_dir);
  if (references.empty()) {
    throw InputError(SourceLocation{reference_dir.string(), 0, 0, {}},
                     "no reference frames (files named frame_<number>.png or .exr)");
  }
  const fs::path diff_dir = o.diff_dir;
  std::vector<FrameComparison> results;
  std::error_code ec;
  if (fs::is_directory(o.candidate, ec)) {
    results = compare_frame_folders(reference_dir, o.candidate, o.tolerance, diff_dir);
  } else {
    const Scene scene = load_scene(o.candidate);
    const TemporaryFolder rendered;
    results = compare_scene_with_references(scene, reference_dir, rendered.path(), o.tolerance,
                                            diff_dir, o.threads);
    for (const FrameComparison& c : results) {
      if (c.passed() || c.missing) continue;
      // Keep the rendered frame beside its diff: the temporary folder goes away.
      const fs::path kept =
          diff_dir / (c.reference.stem().string() + ".actual" + c.actual.extension().string());
      fs::create_directories(diff_dir, ec);
      // Copied atomically (never through a file or symlink already at the name).
      write_file_atomically(kept, read_input_file(c.actual, "rendered frame", {}, 4ull << 30));
    }
  }
  int differing = 0;
  for (const FrameComparison& c : results) {
    if (c.passed()) continue;
    ++differing;
    print_output(c.line());
  }
  if (!o.quiet) {
    std::printf(
        "compared %zu frames with %s: %d differ (tolerance: %.4g per channel, %.4g %% of pixels)\n",
        results.size(), shown(reference_dir.string()).c_str(), differing, o.tolerance.fail,
        o.tolerance.fail_percent);
  }
  return differing == 0 ? static_cast<int>(ExitCode::kOk) : static_cast<int>(ExitCode::kDifferent);
}

}  // namespace

void add_compare_command(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<CompareCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare rendered frames with reference frames (golden images)");
  cmd->add_option("reference", options->reference_dir,
                  "Folder of reference frames (frame_<n>.png|exr)")
      ->required();
  cmd->add_option("candidate", options->candidate, "A scene to render, or a folder of frames")
      ->required();
  add_real_option(*cmd, "--fail", options->tolerance.fail,
                  "A pixel fails when a channel differs by more than this (0-1)", {0.0});
  add_real_option(*cmd, "--fail-percent", options->tolerance.fail_percent,
                  "A frame differs when more than this percentage of its pixels fail",
                  {0.0, 100.0});
  cmd->add_option("--diff-dir", options->diff_dir, "Where to write the difference images")
      ->capture_default_str();
  add_integer_option(*cmd, "--threads", options->threads,
                     "Worker threads when rendering (default: every core)", kNonNegativeIntegers)
      ->default_str("");
  cmd->add_flag("-q,--quiet", options->quiet, "Only the lines of differing frames");
  cmd->callback([options, &result] { result.exit_code = run_compare(*options); });
}

}  // namespace ndr::cli
