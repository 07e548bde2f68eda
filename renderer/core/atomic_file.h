#pragma once
// AtomicFile: write an output under a temporary name in the same folder, then rename it into
// place, so that an interrupted run never leaves a half-written file behind. Every writer in
// ndrender (frames, glTF, POV-Ray scenes, CSV, plots) goes through it.

#include <filesystem>
#include <string>

namespace ndr {

class AtomicFile {
 public:
  // Chooses a temporary path beside `target` ("<dir>/.<name>.<pid>.<n>.tmp", keeping the
  // extension last so that format-sniffing writers such as OpenImageIO still see it).
  // Throws OutputError if the folder does not exist or is not writable.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }

  // Renames the temporary file onto the target. Throws OutputError on failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Writes `contents` to `target` atomically.
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

}  // namespace ndr
