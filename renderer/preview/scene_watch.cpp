#include <ndrender/preview/scene_watch.h>

#include <system_error>
#include <utility>

namespace ndr {

SceneWatch::SceneWatch(std::filesystem::path scene) : scene_(std::move(scene)) { record({}); }

SceneWatch::Stamp SceneWatch::stamp(const std::filesystem::path& path) {
  Stamp s;
  s.path = path;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  s.exists = !ec && std::filesystem::exists(status);
  if (!s.exists) return s;
  s.size = std::filesystem::is_regular_file(status) ? std::filesystem::file_size(path, ec) : 0;
  s.time = std::filesystem::last_write_time(path, ec);
  return s;
}

void SceneWatch::record(const std::vector<std::filesystem::path>& data_files) {
  stamps_.clear();
  stamps_.push_back(stamp(scene_));
  for (const auto& file : data_files) stamps_.push_back(stamp(file));
}

bool SceneWatch::changed() {
  bool any = false;
  for (Stamp& s : stamps_) {
    Stamp now = stamp(s.path);
    if (now == s) continue;
    s = std::move(now);
    any = true;
  }
  return any;
}

}  // namespace ndr
