#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/core/image_limits.h>
#include <ndrender/core/input_file.h>
#include <ndrender/core/join_names.h>
#include <ndrender/core/json_reader.h>
#include <ndrender/core/number_text.h>
#include <ndrender/output/render_manifest.h>
#include <ndrender/scene/scene_files.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_parser.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>

#ifndef NDRENDER_VERSION
#define NDRENDER_VERSION "unknown"
#endif

namespace ndr {

namespace fs = std::filesystem;

namespace {

// 64-bit FNV-1a over a sequence of byte strings.
class Fnv1a64 {
 public:
  void add(const std::string& bytes) {
    for (unsigned char c : bytes) {
      hash_ ^= c;
      hash_ *= 0x100000001b3ULL;
    }
  }
  std::string hex() const {
    char text[32];
    std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

// Every extension of encode/image_writer.h's image_formats(): "png", "exr", "tif", …
std::vector<std::string> extensions() {
  std::vector<std::string> out;
  for (const ImageFormatName& f : image_formats()) out.emplace_back(f.extension);
  return out;
}

const std::regex& frame_name() {
  static const std::regex re("frame_([0-9]+)\\.(" + join_names(extensions(), "|") + ")");
  return re;
}

// Member `key` of the object `v`, which the manifest must have.
JsonValue required(const JsonValue& v, std::string_view key) {
  if (const std::optional<JsonValue> member = v.member(key)) return *member;
  v.fail(v.name() + " has no \"" + std::string(key) + "\"; expected what `ndrender render` writes");
}

// A whole number lo … hi (never a fraction, and never cast from out of range).
int integer_in(const JsonValue& v, long long lo, long long hi, const std::string& what) {
  const std::string expected = what + " " + std::to_string(lo) + " … " + std::to_string(hi);
  const long long n = v.as_integer(expected);
  if (n < lo || n > hi)
    v.fail(v.name() + " is " + printable(v.number_text()) + "; expected " + expected);
  return static_cast<int>(n);
}

// The optional member `key`: nullopt when missing, else a number lo … hi (or 0 when zero_allowed).
std::optional<double> real_in(const JsonValue& object, std::string_view key, double lo, double hi,
                              bool zero_allowed, const std::string& what) {
  const std::optional<JsonValue> v = object.member(key);
  if (!v) return std::nullopt;
  const std::string expected = what + " " + number_text(lo) + " … " + number_text(hi);
  const double x = v->as_number(expected);
  if (!(zero_allowed && x == 0) && !(x >= lo && x <= hi)) {
    v->fail(v->name() + " is " + printable(v->number_text()) + "; expected " + expected);
  }
  return x;
}

RenderManifest manifest_of(const JsonValue& root) {
  root.as_object("render manifest", "an object, as `ndrender render` writes it");
  constexpr long long kMaxInt = std::numeric_limits<int>::max();
  RenderManifest m;
  m.version = required(root, "ndrender").as_string("ndrender's version");
  m.scene_hash = required(root, "scene").as_string("the scene's hash");
  const JsonValue frames = required(root, "frames");
  frames.as_object("frames", "an object {\"first\", \"last\", \"count\"}");
  m.first = integer_in(required(frames, "first"), 0, kMaxFrames - 1, "a frame");
  m.last = integer_in(required(frames, "last"), 0, kMaxFrames - 1, "a frame");
  m.count = integer_in(required(frames, "count"), 1, kMaxFrames, "a frame count");
  if (m.first > m.last || m.last >= m.count) {
    frames.fail(frames.name() + " are " + std::to_string(m.first) + " … " + std::to_string(m.last) +
                " of " + std::to_string(m.count) + "; expected first ≤ last < count");
  }
  m.width = integer_in(required(root, "width"), 1, kMaxInt, "a width in pixels");
  m.height = integer_in(required(root, "height"), 1, kMaxInt, "a height in pixels");
  const JsonValue format = required(root, "format");
  const std::vector<std::string> formats = extensions();
  if (!format.is_string() ||
      std::find(formats.begin(), formats.end(), format.string()) == formats.end()) {
    format.wrong_type("one of " + join_names(formats));
  }
  m.format = format.string();
  const JsonValue bits = required(root, "bits");
  const long long b = bits.as_integer("8, 16 or 32 bits");
  if (b != 8 && b != 16 && b != 32) {
    bits.fail(bits.name() + " is " + printable(bits.number_text()) + "; expected 8, 16 or 32 bits");
  }
  m.bits = static_cast<int>(b);
  m.pixel_scale =
      real_in(root, "pixel_scale", kMinPixelScale, kMaxPixelScale, false, "a pixel scale");
  m.dpi = real_in(root, "dpi", kMinDpi, kMaxDpi, true, "0 (none) or a resolution in dpi");
  return m;
}

}  // namespace

std::vector<std::string> RenderManifest::differences(const RenderManifest& o) const {
  std::vector<std::string> out;
  if (scene_hash != o.scene_hash) out.push_back("the scene (or a file it reads)");
  if (first != o.first || last != o.last || count != o.count) out.push_back("the frame count");
  if (width != o.width || height != o.height) {
    out.push_back("the image size (" + std::to_string(o.width) + "×" + std::to_string(o.height) +
                  " → " + std::to_string(width) + "×" + std::to_string(height) + ")");
  }
  if (format != o.format || bits != o.bits) {
    out.push_back("the format (" + o.format + " " + std::to_string(o.bits) + " bit → " + format +
                  " " + std::to_string(bits) + " bit)");
  }
  const auto text = [](const std::optional<double>& x) {
    return x ? number_text(*x) : std::string("not recorded");
  };
  if (!pixel_scale || !o.pixel_scale || *pixel_scale != *o.pixel_scale) {
    out.push_back("the pixel scale (" + text(o.pixel_scale) + " → " + text(pixel_scale) + ")");
  }
  if (!dpi || !o.dpi || *dpi != *o.dpi) {
    out.push_back("the resolution (dpi " + text(o.dpi) + " → " + text(dpi) + ")");
  }
  return out;
}

RenderManifest describe_render(const Scene& scene, ImageFormat format, int bits,
                               const std::optional<SceneText>& text) {
  RenderManifest m;
  m.version = NDRENDER_VERSION;
  Fnv1a64 hash;
  hash.add(text ? text->text : read_input_file(scene.source_path, "scene file"));
  const SceneDescription description =
      text ? parse_scene(text->text, scene.source_path, text->directory)
           : parse_scene_file(scene.source_path);
  for (const fs::path& path : scene_data_files(description)) {
    hash.add(path.filename().string());
    hash.add(read_input_file(path, "file", {}, kMaxMeshFileBytes));
  }
  m.scene_hash = hash.hex();
  m.first = 0;
  m.last = scene.animation.frame_count - 1;
  m.count = scene.animation.frame_count;
  m.width = scene.image.width;
  m.height = scene.image.height;
  m.format = extension_of(format);
  m.bits = format == ImageFormat::kExr ? 32 : bits;
  return m;
}

RenderManifest parse_manifest(std::string_view text, const std::string& file) {
  try {
    const JsonDocument document = JsonDocument::parse(text, file, "the render manifest");
    return manifest_of(document.root());
  } catch (const InputError& e) {
    throw InputError(e.where(), e.message() + " (remove the manifest, or use render --clean)");
  }
}

std::optional<RenderManifest> read_manifest(const fs::path& dir) {
  const fs::path path = dir / kManifestName;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return std::nullopt;
  return parse_manifest(read_input_file(path, "render manifest", {}, 1 << 20), path.string());
}

std::string manifest_text(const RenderManifest& m) {
  nlohmann::ordered_json j;
  j["ndrender"] = m.version;
  j["scene"] = m.scene_hash;
  j["frames"] = {{"first", m.first}, {"last", m.last}, {"count", m.count}};
  j["width"] = m.width;
  j["height"] = m.height;
  j["format"] = m.format;
  j["bits"] = m.bits;
  if (m.pixel_scale) j["pixel_scale"] = *m.pixel_scale;
  if (m.dpi) j["dpi"] = *m.dpi;
  // Invalid UTF-8 in a string read from an earlier manifest is written as U+FFFD, never thrown.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void write_manifest(const fs::path& dir, const RenderManifest& m) {
  write_file_atomically(dir / kManifestName, manifest_text(m));
}

bool operator==(const RenderManifest& a, const RenderManifest& b) {
  return a.version == b.version && a.scene_hash == b.scene_hash && a.first == b.first &&
         a.last == b.last && a.count == b.count && a.width == b.width && a.height == b.height &&
         a.format == b.format && a.bits == b.bits && a.pixel_scale == b.pixel_scale &&
         a.dpi == b.dpi;
}

std::vector<fs::path> frames_outside(const fs::path& dir, int frame_count) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::smatch match;
    if (!std::regex_match(name, match, frame_name())) continue;
    const std::string digits = match[1].str();
    // More digits than an int holds is outside any animation.
    const bool outside = digits.size() > 9 || std::stoll(digits) >= frame_count;
    if (outside) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<int> frame_file_number(const std::string& name) {
  std::smatch match;
  if (!std::regex_match(name, match, frame_name())) return std::nullopt;
  const std::string digits = match[1].str();
  if (digits.size() > 9) return std::nullopt;  // more than any frame number
  return static_cast<int>(std::stoll(digits));
}

}  // namespace ndr
