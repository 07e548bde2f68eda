#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ndr {
namespace {

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (1ull << 30) && bytes % (1ull << 30) == 0)
    return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (1ull << 20) && bytes % (1ull << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder";
  if (S_ISFIFO(mode)) return "is a FIFO, not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

// Closes the descriptor on every path out of read_input_file.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            const SourceLocation& where, std::uintmax_t max_bytes) {
  SourceLocation at = where;
  if (at.file.empty()) at.file = path.string();
  const std::string quoted = "the " + what + " '" + path.string() + "'";
  if (path.native().find('\0') != std::string::npos)
    throw InputError(at, "the name of the " + what + " holds a NUL character; expected a path");

  // Refuse what is not a regular file before opening it: opening a FIFO for reading blocks.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR)
      throw InputError(at, "cannot find " + quoted + "; expected an existing file" +
                               (path.is_relative() && !where.file.empty()
                                    ? " (relative paths are taken from the scene file's folder)"
                                    : ""));
    throw InputError(at, "cannot open " + quoted + ": " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode))
    throw InputError(at, quoted + " " + file_kind(st.st_mode) + "; expected a file");

  // O_NONBLOCK: if the name was swapped for a FIFO since stat(), open() still returns at once,
  // and the fstat() below refuses it.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) throw InputError(at, "cannot open " + quoted + ": " + std::strerror(errno));
  if (::fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode))
    throw InputError(at, quoted + " " + file_kind(st.st_mode) + "; expected a file");
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes)
    throw InputError(at, quoted + " is " + size_text(size) + "; expected at most " +
                             size_text(max_bytes) + ", the limit for " + what + "s");

  std::string text;
  text.resize(static_cast<std::size_t>(size));
  std::size_t done = 0;
  for (;;) {
    if (done == text.size()) {
      // The file may have grown since fstat(): read on in steps, still within the limit.
      if (text.size() >= max_bytes) {
        char probe;
        const ssize_t n = ::read(file.fd, &probe, 1);
        if (n == 0) break;
        if (n > 0)
          throw InputError(at, quoted + " is larger than " + size_text(max_bytes) +
                                   "; expected at most that, the limit for " + what + "s");
      } else {
        text.resize(static_cast<std::size_t>(
            std::min<std::uintmax_t>(max_bytes, std::max<std::size_t>(4096, text.size() * 2))));
      }
    }
    const ssize_t n = ::read(file.fd, text.data() + done, text.size() - done);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(at, "cannot read " + quoted + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  return text;
}

TextPosition text_position(std::string_view text, std::size_t byte) {
  TextPosition p;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((c & 0xC0) != 0x80) {  // UTF-8 continuation bytes do not start a new column
      ++p.column;
    }
  }
  return p;
}

}  // namespace ndr
