#pragma once
// RenderManifest: DIR/ndrender.json, what a folder of frames holds, so that two renders never mix
// in one folder. It describes the whole animation, not one run: every shard of a farm render
// writes the same manifest, and a resumed run must find the same one.
//
//   {"ndrender": "0.1.0", "scene": "fnv1a64:…", "frames": {"first": 0, "last": 59,
//    "count": 60}, "width": 960, "height": 720, "format": "png", "bits": 8,
//    "pixel_scale": 1, "dpi": 0}
//
// "scene" is a content hash (64-bit FNV-1a, enough to notice an edit, not a security measure) of
// the scene file's bytes followed by those of every file it reads (OFF and point files, in scene
// order). With it, the manifest records everything a frame file's bytes depend on that is not in
// the scene: the size (after --width/--height and --pixel-scale), the format and bits, the pixel
// scale (which also widens every stroke, dot and text) and the resolution recorded in the file
// (--dpi; 0: none). Not recorded: the thread count and SIMD level (the pixels are the same for
// any) and the PNG compression (another encoding of the same pixels). A manifest written before
// "pixel_scale" and "dpi" were recorded reads with those unknown (nullopt), which differs from
// every value: such a folder is never resumed. Written atomically (core/atomic_file.h).
//
// The frames of a folder are its files frame_<digits>.<ext>, for every extension of
// image_formats() (encode/image_writer.h; frame_files.h names them);
// frames_outside() finds those whose number is not a frame of the animation, left by an earlier
// render of a longer animation (ffmpeg's %04d would put them into a video), and
// frame_file_number() reads a frame file's number from its name.

#include <ndrender/encode/image_writer.h>
#include <ndrender/scene/scene.h>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ndr {

struct RenderManifest {
  std::string version;  // ndrender's
  std::string scene_hash;
  int first = 0, last = 0, count = 0;  // the animation's frames
  int width = 0, height = 0;
  std::string format;  // an extension of image_formats(): "png", "exr", …
  int bits = 8;
  std::optional<double> pixel_scale = 1.0;  // render --pixel-scale; nullopt: not recorded
  std::optional<double> dpi = 0.0;          // render --dpi as written into frames; 0: none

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
// a number that is a fraction or out of range (frames 0 ≤ first ≤ last < count ≤ kMaxFrames,
// sizes within an int, bits
// 8, 16 or 32, a pixel scale within the CLI's range, a dpi of 0 or within its range), a format
// that is not one of image_formats(). "pixel_scale" and "dpi" may be missing (older manifests).
std::optional<RenderManifest> read_manifest(const std::filesystem::path& dir);
void write_manifest(const std::filesystem::path& dir, const RenderManifest& manifest);
// The two halves without the file: the manifest in `text` (errors as read_manifest's, at `file`),
// and the text write_manifest writes. parse_manifest(manifest_text(m)) == m for every m it reads.
RenderManifest parse_manifest(std::string_view text, const std::string& file);
std::string manifest_text(const RenderManifest& manifest);
bool operator==(const RenderManifest& a, const RenderManifest& b);

// The frame files in `dir` (any of the frame extensions) whose number is ≥ frame_count, sorted.
std::vector<std::filesystem::path> frames_outside(const std::filesystem::path& dir,
                                                  int frame_count);
// The number of a frame file's name frame_<digits>.<ext> (any frame extension), or nullopt for
// any other name (or more digits than a frame number has).
std::optional<int> frame_file_number(const std::string& name);

}  // namespace ndr
