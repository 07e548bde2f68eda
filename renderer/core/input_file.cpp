#include <fcntl.h>
#include <ndrender/core/huge_pages.h>
#include <ndrender/core/input_file.h>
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

std::optional<std::string> input_file_problem(const std::filesystem::path& path,
                                              const std::string& what, const std::string& given) {
  const bool relative = !given.empty() && std::filesystem::path(given).is_relative();
  const std::string quoted =
      "the " + what + " '" + printable(given.empty() ? path.string() : given, 4096) + "'" +
      (relative ? " (looked for '" + printable(path.string(), 4096) + "')" : "");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) {
      return "cannot find " + quoted + "; expected an existing file" +
             (relative ? ", relative to the scene file's folder" : "");
    }
    return "cannot open " + quoted + ": " + std::strerror(errno);
  }
  if (!S_ISREG(st.st_mode)) return quoted + " " + file_kind(st.st_mode) + "; expected a file";
  return std::nullopt;
}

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

  // The size fstat() gave is read into place; whatever follows (a file that grew since, or one
  // whose size the kernel does not report, as in /proc) is appended in small steps, so memory
  // stays the file's size and the limit holds either way.
  // A big file's buffer in huge pages (core/huge_pages.h): a 74 MB point file's 18 000 page
  // faults become 37.
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  advise_huge_pages(text.data(), static_cast<std::size_t>(size));
  text.resize(static_cast<std::size_t>(size));
  std::size_t done = 0;
  char chunk[1 << 16];
  for (;;) {
    const bool in_place = done < text.size();
    char* into = in_place ? text.data() + done : chunk;
    const std::size_t room = in_place ? text.size() - done : sizeof chunk;
    const ssize_t n = ::read(file.fd, into, room);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(at, "cannot read " + quoted + ": " + std::strerror(errno));
    }
    if (!in_place) {
      if (done + static_cast<std::size_t>(n) > max_bytes)
        throw InputError(at, quoted + " is larger than " + size_text(max_bytes) +
                                 "; expected at most that, the limit for " + what + "s");
      text.append(chunk, static_cast<std::size_t>(n));
    }
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);  // a file that shrank since fstat()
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
