#include <ndrender/core/error.h>
#include <ndrender/core/output_folder.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace ndr {

namespace fs = std::filesystem;

void make_output_folder(const fs::path& dir, const std::string& what) {
  std::error_code created;
  fs::create_directories(dir, created);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    // The reason the folder could not be made, not the ENOENT of looking for it afterwards.
    const std::string reason = created ? created.message() : std::strerror(errno);
    throw OutputError(dir.string(), "cannot create " + what + ": " + reason);
  }
  if (!S_ISDIR(st.st_mode)) {
    throw OutputError(dir.string(),
                      "cannot create " + what + ": a file of that name is in the way");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw OutputError(dir.string(), what + " is not writable: " + std::strerror(errno));
  }
}

std::optional<std::string> output_target_problem(const fs::path& target) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) return std::nullopt;  // missing: to be created
  if (S_ISREG(st.st_mode) || S_ISLNK(st.st_mode)) return std::nullopt;
  if (S_ISDIR(st.st_mode)) return "is a folder";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device";
  if (S_ISSOCK(st.st_mode)) return "is a socket";
  return "is not a regular file";
}

void check_output_target(const fs::path& target, const std::string& what) {
  if (const std::optional<std::string> problem = output_target_problem(target)) {
    throw OutputError(target.string(), *problem + "; expected a file name for " + what);
  }
}

}  // namespace ndr
