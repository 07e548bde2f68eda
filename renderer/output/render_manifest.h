#pragma once
// RenderManifest: DIR/ndrender.json, what a folder of frames holds, so that two renders never mix
// in one folder. It describes the whole animation, not one run: every shard of a farm render
// writes the same manifest, and a resumed run must find the same one.
//
//   {"ndrender": "0.1.0", "scene": "fnv1a64:…", "frames": {"first": 0, "last": 59,
//    "count": 60}, "width": 960, "height": 720, "format": "png", "bits": 8}
//
// "scene" is a content hash (64-bit FNV-1a, enough to notice an edit, not a security measure) of
// the scene file's bytes followed by those of every file it reads (OFF and point files, in scene
// order). Written atomically (core/atomic_file.h).
//
// The frames of a folder are its files frame_<digits>.<ext>, for every extension of
// image_formats() (encode/image_writer.h; frame_files.h names them);
// frames_outside() finds those whose number is not a frame of the animation, left by an earlier
// render of a longer animation (ffmpeg's %04d would put them into a video).

#include <ndrender/encode/image_writer.h>
#include <ndrender/scene/scene.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

struct RenderManifest {
  std::string version;  // ndrender's
  std::string scene_hash;
  int first = 0, last = 0, count = 0;  // the animation's frames
  int width = 0, height = 0;
  std::string format;  // an extension of image_formats(): "png", "exr", …
  int bits = 8;

  // The fields that differ from `other`, named for a message ("the scene", "the image size", …);
  // the version is not compared (a newer ndrender may resume).
  std::vector<std::string> differences(const RenderManifest& other) const;
};

inline constexpr const char* kManifestName = "ndrender.json";

// The text a scene was built from when it has no file of its own (the Python module's
// Scene.from_json and from_dict): hashed in place of the file's bytes.
struct SceneText {
  std::string text;
  std::string directory;  // where its relative file names point
};

// The manifest of rendering `scene` (as loaded from scene.source_path, or built from `text`) in
// this format. Throws InputError if the scene file or a file it reads cannot be read.
RenderManifest describe_render(const Scene& scene, ImageFormat format, int bits,
                               const std::optional<SceneText>& text = std::nullopt);

// The manifest in `dir`, or nullopt when there is none. Read with core/json_reader.h; throws
// InputError at the place (file:line:col) when it exists but is not one: not JSON, a key missing,
// a number that is a fraction or out of range (frames 0 … kMaxFrames, sizes within an int, bits
// 8, 16 or 32), a format that is not one of image_formats().
std::optional<RenderManifest> read_manifest(const std::filesystem::path& dir);
void write_manifest(const std::filesystem::path& dir, const RenderManifest& manifest);

// The frame files in `dir` (any of the frame extensions) whose number is ≥ frame_count, sorted.
std::vector<std::filesystem::path> frames_outside(const std::filesystem::path& dir,
                                                  int frame_count);
// Every frame file in `dir` (frame_<digits>.<ext>) and every temporary an interrupted
// writer left of one (.frame_….tmp.<ext>), sorted: what `render --clean` removes.
std::vector<std::filesystem::path> render_files(const std::filesystem::path& dir);

}  // namespace ndr
