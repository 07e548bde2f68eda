#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace ndr {
namespace fs = std::filesystem;

namespace {
std::atomic<unsigned> g_temp_counter{0};
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  fs::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(target_.string(), "folder '" + dir.string() + "' does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw OutputError(target_.string(), "folder '" + dir.string() + "' is not writable");
  }
  temp_ = dir / ("." + target_.stem().string() + "." + std::to_string(::getpid()) + "." +
                 std::to_string(g_temp_counter++) + ".tmp" + target_.extension().string());
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec)
    throw OutputError(target_.string(),
                      "cannot rename the finished file into place: " + ec.message());
  committed_ = true;
}

void write_file_atomically(const fs::path& target, const std::string& contents) {
  AtomicFile file(target);
  {
    std::ofstream out(file.temp_path(), std::ios::binary);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw OutputError(target.string(), "write failed (disk full?)");
  }
  file.commit();
}

}  // namespace ndr
