#pragma once
// AtomicFile: write an output under a temporary name in the same folder, then rename it into
// place, so that an interrupted or failed run never leaves a half-written file under the final
// name. Every writer in ndrender (frames, GIF previews, glTF, POV-Ray scenes, CSV, plots) goes
// through it.
//
// The temporary is created by mkostemps(): "<dir>/.<stem>.XXXXXX.tmp<ext>", where XXXXXX is six
// random letters and digits chosen by the C library, opened with O_CREAT|O_EXCL (so a planted
// file or symlink at that name is never opened or followed: mkostemps picks another name), then
// fchmod'ed to 0644 minus the umask (mkstemp itself creates 0600). All writes go to that
// descriptor, never to the name: an attacker who can rename entries in a shared folder can swap
// the name under us, but not what the descriptor points at. The extension stays last so that
// format-sniffing writers (OpenImageIO) still see it. output/stale_temporaries.h finds what an
// interrupted writer leaves behind by this pattern (temporary_name_for()).
//
// A name fits in kMaxNameBytes (255, NAME_MAX of Linux's file systems), and the temporary is 12
// bytes longer than the target's name. When that does not fit, the temporary is
// "<dir>/.<stem cut>~<hash>.XXXXXX.tmp<ext>": the stem cut at a UTF-8 boundary so the whole name
// is at most 255 bytes, and <hash> the 8 hex digits of the 32-bit FNV-1a hash of the target's whole
// name, so that two long names alike in their first 230 bytes still have their own temporaries
// (an extension of more than 16 bytes is then left out as well). The target's folder must exist
// and be writable, and the target must not be a folder, FIFO or device
// (core/output_folder.h's output_target_problem).

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace ndr {

// The longest file name (one path component) in bytes.
inline constexpr std::size_t kMaxNameBytes = 255;

// The temporary's name for `target`, around mkostemps's six random characters: the file name is
// prefix + "XXXXXX" + suffix (prefix ".<stem>." or ".<stem cut>~<hash>.", suffix ".tmp<ext>").
struct TemporaryName {
  std::string prefix;
  std::string suffix;
};
TemporaryName temporary_name_for(const std::filesystem::path& target);

class AtomicFile {
 public:
  // Creates the temporary file beside `target`. Throws OutputError if the folder does not exist,
  // is not writable (saying why: a read-only file system, no permission), if `target` is a
  // folder, FIFO or device, or if the file cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // closes the descriptor and removes the temporary unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // The open, writable descriptor of the temporary file (−1 after commit()).
  int fd() const { return fd_; }

  // Appends all of `bytes` to what write() wrote before. Throws OutputError naming the target on
  // any failure (a full disk: ENOSPC, a quota, an I/O error).
  void write(std::string_view bytes);

  // Closes the descriptor (a failed close is a failed write: NFS and quotas report there), then
  // renames the temporary onto the target. Throws OutputError on failure; the temporary is then
  // removed by the destructor and the target is untouched.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  long long written_ = 0;  // bytes appended by write()
  bool committed_ = false;
};

// Writes `contents` to `target` atomically. Throws OutputError naming `target`.
void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

// Writes all of `size` bytes at `offset` of `fd`, retrying short writes and EINTR; returns 0 or
// the errno of the failure (ENOSPC when the device accepted nothing more).
int write_all_at(int fd, const void* data, std::size_t size, long long offset);

}  // namespace ndr
