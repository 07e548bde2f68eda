#include <ndrender/core/error.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/output_policy.h>
#include <ndrender/output/stale_temporaries.h>
#include <unistd.h>

#include <system_error>

namespace ndr {

namespace fs = std::filesystem;

namespace {

// The folder, created if missing; OutputError unless it is a writable folder.
fs::path make_output_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(dir.string(), "cannot create the output folder" +
                                        (ec ? ": " + ec.message() : std::string()));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw OutputError(dir.string(), "the output folder is not writable");
  }
  return dir;
}

// An earlier render's frame files, temporaries and manifest, removed; returns them.
std::vector<fs::path> remove_render_files(const fs::path& dir) {
  std::vector<fs::path> files = render_files(dir);
  std::error_code ec;
  if (fs::exists(dir / kManifestName, ec)) files.push_back(dir / kManifestName);
  for (const fs::path& file : files) {
    if (!fs::remove(file, ec) && ec) {
      throw OutputError(file.string(), "cannot remove it: " + ec.message());
    }
  }
  return files;
}

// Under resume, a manifest of another render is refused, naming what changed.
void check_resume(const fs::path& dir, const RenderManifest& manifest,
                  const RenderManifest& existing) {
  const std::vector<std::string> changed = manifest.differences(existing);
  if (changed.empty()) return;
  std::string what;
  for (const std::string& c : changed) what += (what.empty() ? "" : ", ") + c;
  throw InputError(SourceLocation{(dir / kManifestName).string(), 0, 0, {}},
                   "--resume: this folder holds another render: " + what +
                       " changed; expected the same scene, size and format (rerun with "
                       "--clean instead of --resume to start over)");
}

// The warning about frame files outside the animation's frames, if there are any.
std::optional<std::string> outside_frames_warning(const fs::path& dir, int frame_count) {
  const std::vector<fs::path> outside = frames_outside(dir, frame_count);
  if (outside.empty()) return std::nullopt;
  return dir.string() + " holds " + std::to_string(outside.size()) +
         " frame files outside this animation's frames 0-" + std::to_string(frame_count - 1) +
         " (the first is " + outside.front().filename().string() +
         "); render --clean removes them, or use another folder";
}

}  // namespace

ClaimedOutput claim_output_folder(const Scene& scene, const OutputRequest& request) {
  ClaimedOutput out;
  out.dir = make_output_folder(output_folder_or_default(request.folder.string(), scene.name));
  const RenderManifest manifest =
      describe_render(scene, request.format, request.bits, request.scene_text);
  if (request.clean) out.removed = remove_render_files(out.dir);
  const std::optional<RenderManifest> existing = read_manifest(out.dir);
  if (existing && request.resume) check_resume(out.dir, manifest, *existing);
  out.resume = request.resume;
  if (auto warning = outside_frames_warning(out.dir, scene.animation.frame_count)) {
    out.warnings.push_back(std::move(*warning));
  }
  // Rewritten only when it changes: a resumed run (or a shard) writes nothing it need not.
  if (!existing || !manifest.differences(*existing).empty() ||
      existing->version != manifest.version) {
    write_manifest(out.dir, manifest);
  }
  return out;
}

std::vector<fs::path> remove_stale_temporaries(const fs::path& dir, const std::vector<int>& frames,
                                               int frame_count, const std::string& extension) {
  std::vector<fs::path> removed;
  for (int f : frames) {
    for (const fs::path& temp : stale_temporaries(frame_path(dir, f, frame_count, extension))) {
      std::error_code ec;
      if (!fs::remove(temp, ec) && ec) {
        throw OutputError(temp.string(), "cannot remove the stale temporary file: " + ec.message());
      }
      removed.push_back(temp);
    }
  }
  return removed;
}

}  // namespace ndr
