#pragma once
// What the tests of outputs under hostile conditions share (output_faults_test.cpp,
// video_faults_test.cpp): the ndrender executable run as a user runs it, and a small tmpfs that
// fills up (mounted by the test, which runs as root; NDR_MOUNT_OR_SKIP skips with a message where
// mount is not allowed).
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ndr::test {

namespace fs = std::filesystem;

inline const std::string kScene =
    std::string(NDRENDER_SOURCE_DIR) + "/tests/farm/tiny_animation.json";
constexpr int kFrames = 10;
constexpr int kWidth = 240, kHeight = 180;  // --width/--height: frames of a few KB each

inline fs::path output_faults_scratch(const std::string& name) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "output_faults" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct CommandRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs ndrender with `args` (already shell-quoted where needed).
inline CommandRun ndrender(const std::string& args) {
  const fs::path log = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "output_faults" /
                       ("run_" + std::to_string(::getpid()) + ".log");
  fs::create_directories(log.parent_path());  // a test may run first in a fresh build
  const std::string command =
      std::string("'") + NDRENDER_EXE + "' " + args + " >'" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  CommandRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.output = bytes_of(log);
  fs::remove(log);
  return run;
}

inline std::string render_args(const fs::path& out, const std::string& extra) {
  return "render '" + kScene + "' -o '" + out.string() + "' -q --width " + std::to_string(kWidth) +
         " --height " + std::to_string(kHeight) + " " + extra;
}

// A tmpfs of a given size, unmounted (lazily, so a failed test cannot leave it busy) at the end.
class Tmpfs {
 public:
  explicit Tmpfs(std::size_t bytes) {
    std::string name = (fs::temp_directory_path() / "ndr_tmpfs_XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) return;
    dir_ = name;
    const std::string options = "size=" + std::to_string(bytes) + ",mode=0755";
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      error_ = std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  ~Tmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    if (!dir_.empty()) ::rmdir(dir_.c_str());
  }
  Tmpfs(const Tmpfs&) = delete;
  Tmpfs& operator=(const Tmpfs&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  const fs::path& dir() const { return dir_; }

  bool resize(std::size_t bytes) {
    const std::string options = "size=" + std::to_string(bytes);
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT, options.c_str()) == 0;
  }
  bool make_read_only() {
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }
  // Fills what is left with one file, so that the next write fails at once.
  void fill() {
    std::ofstream filler(dir_ / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), block.size())) {
    }
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string error_ = "no folder for the mount point";
};

#define NDR_MOUNT_OR_SKIP(tmpfs)                                                                 \
  if (!(tmpfs).mounted()) {                                                                      \
    GTEST_SKIP() << "cannot mount a tmpfs (needs root with CAP_SYS_ADMIN): " << (tmpfs).error(); \
  }

// The names of the files in `dir`, sorted.
inline std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace ndr::test
