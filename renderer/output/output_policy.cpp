#include <ndrender/core/error.h>
#include <ndrender/core/output_folder.h>
#include <ndrender/encode/video_format.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/output_policy.h>
#include <ndrender/output/stale_temporaries.h>

#include <algorithm>
#include <system_error>

namespace ndr {

namespace fs = std::filesystem;

namespace {

bool covers(const FrameCoverage& frames, int frame) {
  return !frames || std::binary_search(frames->begin(), frames->end(), frame);
}

FrameCoverage sorted(FrameCoverage frames) {
  if (frames) std::sort(frames->begin(), frames->end());
  return frames;
}

// `files`, removed; OutputError naming the first that cannot be.
void remove_files(const std::vector<fs::path>& files, const char* what) {
  for (const fs::path& file : files) {
    std::error_code ec;
    if (!fs::remove(file, ec) && ec) {
      throw OutputError(file.string(), std::string("cannot remove ") + what + ": " + ec.message());
    }
  }
}

// The temporaries rule's files in `dir` (frames sorted).
std::vector<fs::path> stale_temporaries_in(const fs::path& dir, const FrameCoverage& frames) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::optional<TemporaryOf> of = parse_temporary_name(it->path().filename().string());
    if (!of) continue;
    if (const std::optional<int> frame = frame_file_number(of->stem + of->extension)) {
      if (covers(frames, *frame)) out.push_back(it->path());
    } else if (!frames && (video_format_for("video" + of->extension) ||
                           is_video_intermediate(of->stem + of->extension))) {
      out.push_back(it->path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The frame files in `dir` that `manifest` records and `frames` covers.
std::vector<fs::path> recorded_frames(const fs::path& dir, const RenderManifest& manifest,
                                      const FrameCoverage& frames) {
  std::vector<fs::path> out;
  for (int f = manifest.first; f <= manifest.last; ++f) {
    if (!covers(frames, f)) continue;
    fs::path path = frame_path(dir, f, manifest.count, manifest.format);
    std::error_code ec;
    if (fs::is_regular_file(fs::symlink_status(path, ec)) || fs::is_symlink(path, ec)) {
      out.push_back(std::move(path));
    }
  }
  return out;
}

// How many frame files (frame_<digits>.<ext>) `dir` holds.
std::size_t frame_files_in(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (frame_file_number(it->path().filename().string())) ++n;
  }
  return n;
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
         "), which this render's manifest does not record, so render --clean keeps them: remove "
         "them, or use another folder";
}

struct Cleaned {
  std::vector<fs::path> removed;
  bool manifest_removed = false;
  std::optional<std::string> warning;
};

// clean's part of the rules: `existing` is the folder's manifest (nullopt: none, or `broken`).
Cleaned clean_folder(const fs::path& dir, const std::optional<RenderManifest>& existing,
                     bool broken, const FrameCoverage& frames) {
  Cleaned c;
  c.removed = stale_temporaries_in(dir, frames);
  if (existing) {
    const std::vector<fs::path> own = recorded_frames(dir, *existing, frames);
    c.removed.insert(c.removed.end(), own.begin(), own.end());
  }
  c.manifest_removed = broken || (existing && !frames);
  if (c.manifest_removed) c.removed.push_back(dir / kManifestName);
  std::sort(c.removed.begin(), c.removed.end());
  remove_files(c.removed, "it");
  if (!existing) {
    if (const std::size_t kept = frame_files_in(dir); kept > 0) {
      c.warning = "--clean: " + dir.string() + " has no " + (broken ? "readable " : "") +
                  "manifest (" + kManifestName +
                  ") to say which frame files are a render's own, so it removed only "
                  "temporaries and kept its " +
                  std::to_string(kept) + " frame files";
    }
  }
  return c;
}

}  // namespace

FrameCoverage coverage_of(const std::vector<int>& frames, int frame_count) {
  std::vector<int> all(frames);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  const bool whole = static_cast<int>(all.size()) == frame_count &&
                     (all.empty() || (all.front() == 0 && all.back() == frame_count - 1));
  if (whole) return std::nullopt;
  return all;
}

ClaimedOutput claim_output_folder(const Scene& scene, const OutputRequest& request) {
  ClaimedOutput out;
  out.dir = output_folder_or_default(request.folder.string(), scene.name);
  make_output_folder(out.dir, "the output folder");
  RenderManifest manifest =
      describe_render(scene, request.format, request.bits, request.scene_text);
  manifest.pixel_scale = request.pixel_scale;
  manifest.dpi = request.format == ImageFormat::kExr ? 0.0 : request.dpi;
  const FrameCoverage frames = sorted(request.frames);
  std::optional<RenderManifest> existing;
  bool broken = false;
  try {
    existing = read_manifest(out.dir);
  } catch (const InputError&) {
    if (!request.clean) throw;
    broken = true;  // clean: a manifest that says nothing proves nothing, and goes
  }
  if (request.clean) {
    Cleaned cleaned = clean_folder(out.dir, existing, broken, frames);
    out.removed = std::move(cleaned.removed);
    if (cleaned.warning) out.warnings.push_back(std::move(*cleaned.warning));
    if (cleaned.manifest_removed) existing.reset();
  }
  out.resume = request.resume;
  if (request.resume) {
    if (existing) {
      check_resume(out.dir, manifest, *existing);
    } else {
      out.resume = false;  // nothing proves the frames there are this render's
      if (const std::size_t n = frame_files_in(out.dir); n > 0) {
        out.warnings.push_back("--resume: " + out.dir.string() + " has no manifest (" +
                               kManifestName + ") to prove its " + std::to_string(n) +
                               " frame files are this render's, so every frame is rendered "
                               "again");
      }
    }
  }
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

std::vector<fs::path> remove_stale_temporaries(const fs::path& dir, const FrameCoverage& frames) {
  const std::vector<fs::path> removed = stale_temporaries_in(dir, sorted(frames));
  remove_files(removed, "the stale temporary file");
  return removed;
}

std::vector<fs::path> remove_temporaries_of(const fs::path& output) {
  std::vector<fs::path> removed = stale_temporaries(output);
  if (video_format_for(output) == VideoFormat::kGif) {
    for (const fs::path& intermediate : gif_intermediates(output)) {
      const std::vector<fs::path> more = stale_temporaries(intermediate);
      removed.insert(removed.end(), more.begin(), more.end());
    }
    std::sort(removed.begin(), removed.end());
  }
  remove_files(removed, "the stale temporary file");
  return removed;
}

}  // namespace ndr
