#include <ndrender/core/external_program.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <system_error>

namespace ndr {

namespace fs = std::filesystem;

namespace {

bool is_executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

std::optional<fs::path> find_program(const std::string& name, const char* override_variable) {
  if (const char* env = std::getenv(override_variable); env && *env) {
    if (is_executable(env)) return fs::path(env);
    return std::nullopt;  // an explicit choice that does not exist: no silent fall-back
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    if (d.empty()) continue;
    if (const fs::path p = fs::path(d) / name; is_executable(p)) return p;
  }
  return std::nullopt;
}

OutputError missing_program(const std::string& name, const char* override_variable,
                            const std::string& option, const std::string& install) {
  if (const char* env = std::getenv(override_variable); env && *env) {
    return OutputError(
        option, std::string(override_variable) + "=" + printable(env) + " is not an executable");
  }
  return OutputError(option, name + " not found on PATH (Debian: " + install + "; or set " +
                                 override_variable + ")");
}

fs::path require_program(const std::string& name, const char* override_variable,
                         const std::string& option, const std::string& install) {
  if (auto found = find_program(name, override_variable)) return *found;
  throw missing_program(name, override_variable, option, install);
}

std::string tool_failure(const std::string& name, int status) {
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    const char* description = ::strsignal(signal);
    return name + " was killed by signal " + std::to_string(signal) +
           (description ? " (" + std::string(description) + ")" : std::string());
  }
  if (WIFEXITED(status)) return name + " failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
  return name + " failed (wait status " + std::to_string(status) + ")";
}

std::string read_tool_messages(int fd) {
  std::string text;
  char buffer[4096];
  for (off_t offset = 0;;) {
    const ssize_t n = ::pread(fd, buffer, sizeof buffer, offset);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    offset += n;
  }
  return text;
}

}  // namespace ndr
