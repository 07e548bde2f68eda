#pragma once
// OutputPolicy: what a render may do with the folder its frames go into. The one home of the
// rules that `ndrender render`, `ndrender frames` and the Python module's Scene.render_to follow:
//
//  - the folder is -o DIR, or out/<scene name> (frame_files.h); it is created if missing and must
//    be writable (OutputError, exit 3);
//  - clean: an earlier render's frame files, their temporaries and its manifest are removed first
//    (render_manifest.h's render_files; other files stay);
//  - the folder's manifest (render_manifest.h) says which render it holds: with resume, a manifest
//    of another scene, frame count, size or format is refused (InputError at the manifest, exit 2,
//    naming what changed); with a matching manifest, or none, the complete frames on disk are
//    trusted (render_animation skips them, frame_files.h says which are complete);
//  - frame files outside the animation's frames (an earlier, longer render's) are a warning;
//  - then the manifest of this render is written, unless the one there already says the same.
// It prints nothing: what the caller reports (the files removed, the warnings) comes back as
// values, and each caller says it its own way (the CLI on stdout and stderr, Python as warnings).

#include <ndrender/encode/image_writer.h>
#include <ndrender/output/render_manifest.h>
#include <ndrender/scene/scene.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

struct OutputRequest {
  std::filesystem::path folder;  // -o DIR; empty: out/<scene name>
  ImageFormat format = ImageFormat::kPng;
  int bits = 8;
  bool resume = false;                  // keep the complete frames already there
  bool clean = false;                   // first remove an earlier render's files
  std::optional<SceneText> scene_text;  // a scene built from text, not from its file
};

struct ClaimedOutput {
  std::filesystem::path dir;  // exists and is writable
  bool resume = false;        // the complete frames in `dir` are trusted (RenderOptions::resume)
  std::vector<std::filesystem::path> removed;  // what `clean` removed, sorted
  std::vector<std::string> warnings;           // one line each, without a head
};

// The rules above, in that order. Throws OutputError (the folder, a file that cannot be removed)
// or InputError (a manifest of another render under resume, a manifest that is not one).
ClaimedOutput claim_output_folder(const Scene& scene, const OutputRequest& request);

// `ndrender frames --clean`: the temporaries interrupted writers left beside these frames
// (stale_temporaries.h) of the folder `dir`, removed; returns them, in frame order. Throws
// OutputError naming the first that cannot be removed.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& dir,
                                                            const std::vector<int>& frames,
                                                            int frame_count,
                                                            const std::string& extension);

}  // namespace ndr
