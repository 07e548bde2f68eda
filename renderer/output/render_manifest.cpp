#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/core/input_file.h>
#include <ndrender/output/render_manifest.h>
#include <ndrender/scene/scene_parser.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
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

const std::regex& frame_name() {
  static const std::regex re(R"(frame_([0-9]+)\.(png|exr|tif|svg|pdf))");
  return re;
}

const std::regex& temporary_name() {
  static const std::regex re(R"(\.frame_[0-9]+\..+\.tmp\.(png|exr|tif|svg|pdf))");
  return re;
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
  return out;
}

RenderManifest describe_render(const Scene& scene, ImageFormat format, int bits) {
  RenderManifest m;
  m.version = NDRENDER_VERSION;
  Fnv1a64 hash;
  hash.add(read_input_file(scene.source_path, "scene file"));
  const SceneDescription description = parse_scene_file(scene.source_path);
  for (const ObjectDescription& object : description.objects) {
    if (!object.shape.file) continue;
    const fs::path p = object.shape.file->value;
    const fs::path path = p.is_absolute() ? p : fs::path(description.directory) / p;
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

std::optional<RenderManifest> read_manifest(const fs::path& dir) {
  const fs::path path = dir / kManifestName;
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const std::string text = read_input_file(path, "render manifest", {}, 1 << 20);
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    RenderManifest m;
    m.version = j.at("ndrender").get<std::string>();
    m.scene_hash = j.at("scene").get<std::string>();
    m.first = j.at("frames").at("first").get<int>();
    m.last = j.at("frames").at("last").get<int>();
    m.count = j.at("frames").at("count").get<int>();
    m.width = j.at("width").get<int>();
    m.height = j.at("height").get<int>();
    m.format = j.at("format").get<std::string>();
    m.bits = j.at("bits").get<int>();
    return m;
  } catch (const nlohmann::json::exception&) {
    throw InputError(SourceLocation{path.string(), 0, 0, {}},
                     "is not an ndrender manifest; expected what `ndrender render` writes (remove "
                     "it, or use render --clean)");
  }
}

void write_manifest(const fs::path& dir, const RenderManifest& m) {
  nlohmann::ordered_json j;
  j["ndrender"] = m.version;
  j["scene"] = m.scene_hash;
  j["frames"] = {{"first", m.first}, {"last", m.last}, {"count", m.count}};
  j["width"] = m.width;
  j["height"] = m.height;
  j["format"] = m.format;
  j["bits"] = m.bits;
  write_file_atomically(dir / kManifestName, j.dump(2) + "\n");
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

std::vector<fs::path> render_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (std::regex_match(name, frame_name()) || std::regex_match(name, temporary_name())) {
      out.push_back(it->path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ndr
