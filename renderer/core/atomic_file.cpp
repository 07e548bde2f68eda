#include <fcntl.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/core/output_folder.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

namespace ndr {
namespace fs = std::filesystem;

namespace {

// The process's umask, read without changing it: umask(2) can only be read by setting it, which
// would race with files other threads create meanwhile. Linux ≥ 4.7 reports it in
// /proc/self/status (read each time, about 20 µs, so a changed umask counts); elsewhere 022.
mode_t process_umask() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Umask:", 0) == 0) {
      return static_cast<mode_t>(std::strtol(line.c_str() + 6, nullptr, 8));
    }
  }
  return 022;
}

std::string errno_text(int error) { return std::strerror(error); }

// 32-bit FNV-1a of a name, as 8 hex digits.
std::string name_hash(const std::string& name) {
  std::uint32_t hash = 2166136261u;
  for (unsigned char c : name) {
    hash ^= c;
    hash *= 16777619u;
  }
  static const char kHex[] = "0123456789abcdef";
  std::string text(8, '0');
  for (int i = 7; i >= 0; --i, hash >>= 4) text[static_cast<std::size_t>(i)] = kHex[hash & 15];
  return text;
}

// The first `bytes` bytes of `text` at most, cut before a UTF-8 continuation byte.
std::string utf8_prefix(const std::string& text, std::size_t bytes) {
  if (bytes >= text.size()) return text;
  while (bytes > 0 && (static_cast<unsigned char>(text[bytes]) & 0xC0) == 0x80) --bytes;
  return text.substr(0, bytes);
}

}  // namespace

TemporaryName temporary_name_for(const fs::path& target) {
  const std::string stem = target.stem().string();
  const std::string ext = target.extension().string();
  constexpr std::size_t kRandom = 6;  // mkostemps's XXXXXX
  // Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string.
  TemporaryName name;
  name.suffix = ".tmp";
  if (1 + stem.size() + 1 + kRandom + name.suffix.size() + ext.size() <= kMaxNameBytes) {
    name.suffix += ext;
    name.prefix = ".";
    name.prefix += stem;
    name.prefix += '.';
    return name;
  }
  // The long form: ".<stem cut>~<hash>." with the extension kept when it is short.
  constexpr std::size_t kMaxKeptExtension = 16;
  if (ext.size() <= kMaxKeptExtension) name.suffix += ext;
  const std::string hash = name_hash(target.filename().string());
  const std::size_t fixed = 1 + 1 + hash.size() + 1 + kRandom + name.suffix.size();
  name.prefix = ".";
  name.prefix += utf8_prefix(stem, kMaxNameBytes - fixed);
  name.prefix += '~';
  name.prefix += hash;
  name.prefix += '.';
  return name;
}

int write_all_at(int fd, const void* data, std::size_t size, long long offset) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::pwrite(fd, p, size, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ENOSPC;  // nothing accepted and no error: treat as a full device
    p += n;
    size -= static_cast<std::size_t>(n);
    offset += n;
  }
  return 0;
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  fs::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(target_.string(), "folder '" + dir.string() + "' does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw OutputError(target_.string(),
                      "folder '" + dir.string() + "' is not writable: " + errno_text(errno));
  }
  if (const std::optional<std::string> problem = output_target_problem(target_)) {
    throw OutputError(target_.string(), *problem + "; expected a file name");
  }
  const TemporaryName temporary = temporary_name_for(target_);
  const std::string name = (dir / (temporary.prefix + "XXXXXX" + temporary.suffix)).string();
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  fd_ = ::mkostemps(buffer.data(), static_cast<int>(temporary.suffix.size()), O_CLOEXEC);
  if (fd_ < 0) {
    throw OutputError(target_.string(), "cannot create a temporary file in '" + dir.string() +
                                            "': " + errno_text(errno));
  }
  temp_ = buffer.data();
  // mkstemp creates 0600; outputs are shared files, so 0644 as the umask allows.
  if (::fchmod(fd_, 0644 & ~process_umask()) != 0) {
    const int error = errno;
    ::close(fd_);
    ::unlink(temp_.c_str());
    throw OutputError(target_.string(),
                      "cannot set the temporary file's mode: " + errno_text(error));
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::write(std::string_view bytes) {
  const int error = write_all_at(fd_, bytes.data(), bytes.size(), written_);
  if (error != 0) throw OutputError(target_.string(), "write failed: " + errno_text(error));
  written_ += static_cast<long long>(bytes.size());
}

void AtomicFile::commit() {
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    throw OutputError(target_.string(), "write failed when closing: " + errno_text(errno));
  }
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    throw OutputError(target_.string(),
                      "cannot rename the finished file into place: " + errno_text(errno));
  }
  committed_ = true;
}

void write_file_atomically(const fs::path& target, std::string_view contents) {
  AtomicFile file(target);
  file.write(contents);
  file.commit();
}

}  // namespace ndr
