#pragma once
// OutputPolicy: what a render may do with the folder its frames go into. The one home of the
// rules that `ndrender render`, `ndrender frames` and the Python module's Scene.render_to follow:
//
//  - the folder is -o DIR, or out/<scene name> (frame_files.h); it is created if missing and must
//    be writable (OutputError, exit 3, saying why: core/output_folder.h);
//  - clean removes only what is provably an earlier render's own, before anything else: the frame
//    files its manifest records (its frame count and format: frame_NNNN.<format> for its frames),
//    those of the frames this run renders when it renders part of the animation (--frames,
//    --shard, a frame list), and the manifest itself when it renders all of it; plus the
//    temporaries rule below. Without a manifest (or with one that cannot be read, which is then
//    removed) it removes nothing but temporaries, and when that keeps frame files a warning says
//    so. Other files always stay;
//  - the temporaries rule (also `ndrender frames --clean`): the temporaries interrupted writers
//    left (stale_temporaries.h) of the frames this run covers (any frame extension), and, when it
//    covers the whole animation, of the videos written into the folder (.<name>.XXXXXX.tmp.mp4,
//    .webm, .mov, .gif: a video killed while ffmpeg wrote it, preview.gif's too, and a GIF's
//    intermediates .<name>.gif.palette.XXXXXX.tmp.png and .<name>.gif.frames.XXXXXX.tmp.mkv).
//    Only AtomicFile's own temporary names are ever matched;
//  - resume needs proof: a manifest in the folder that describes this render (manifest's
//    differences(): the scene, frames, size, format and bits, pixel scale, dpi). One of another
//    render is refused (InputError at the manifest, exit 2, naming what changed). Without a
//    manifest nothing on disk is trusted: every frame is rendered again, with a warning when the
//    folder holds frame files. With a matching manifest the complete frames on disk are trusted
//    (render_animation skips them, frame_files.h says which are complete);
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

// The frames a run covers: nullopt for the whole animation, else these frame numbers.
using FrameCoverage = std::optional<std::vector<int>>;

struct OutputRequest {
  std::filesystem::path folder;  // -o DIR; empty: out/<scene name>
  ImageFormat format = ImageFormat::kPng;
  int bits = 8;
  double pixel_scale = 1;               // render --pixel-scale (the scene is already scaled)
  double dpi = 0;                       // the resolution written into the frames; 0: none
  FrameCoverage frames;                 // what this run renders (clean's scope)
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

// The coverage of `frames` out of an animation of `frame_count`: nullopt when they are all of it.
FrameCoverage coverage_of(const std::vector<int>& frames, int frame_count);

// The rules above, in that order. Throws OutputError (the folder, a file that cannot be removed)
// or InputError (a manifest of another render under resume, a manifest that is not one).
ClaimedOutput claim_output_folder(const Scene& scene, const OutputRequest& request);

// The temporaries rule above for the folder `dir`, with `frames` its scope; returns what it
// removed, sorted. Throws OutputError naming the first that cannot be removed.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& dir,
                                                            const FrameCoverage& frames);

// The temporaries of one output file (a --video FILE, a still) that an interrupted writer left
// beside it (a GIF's: its intermediates' too); returns them, sorted. Throws OutputError as above.
std::vector<std::filesystem::path> remove_temporaries_of(const std::filesystem::path& output);

}  // namespace ndr
