#pragma once
// SceneWatch: whether a scene file, or a file it reads (its OFF and point files,
// scene/scene_files.h), has changed since it was last looked at. `ndrender preview` polls it a few
// times a second and reloads the scene when it says so.
//
// A file counts as changed when its modification time, its size or its existence differs from
// what was recorded (an editor that saves by renaming a new file into place changes all three).
// The list of files is read again from the scene at every reload, so a scene that starts naming
// another file is watched for that one too; a scene that does not parse keeps its previous list.

#include <filesystem>
#include <string>
#include <vector>

namespace ndr {

class SceneWatch {
 public:
  explicit SceneWatch(std::filesystem::path scene);

  // True when a watched file differs from the last record (and records it again).
  bool changed();
  // Records the scene file and the files `data_files` as they are now.
  void record(const std::vector<std::filesystem::path>& data_files);
  const std::filesystem::path& scene() const { return scene_; }

 private:
  struct Stamp {
    std::filesystem::path path;
    bool exists = false;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type time;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp(const std::filesystem::path& path);

  std::filesystem::path scene_;
  std::vector<Stamp> stamps_;
};

}  // namespace ndr
