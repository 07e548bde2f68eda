#pragma once
// Reading a whole input file (a scene, an OFF or point file, a matrix, keys, a Gaussian, an
// experiment's CSV), with the error a user understands when it cannot be read, and the 1-based
// line:column of a byte offset (columns count UTF-8 code points, as editors do).
//
// Every input is someone else's file: it must be a regular file (not a folder, FIFO or device,
// which could hang the reader or never end) of at most `max_bytes`, and both are checked on the
// open descriptor before anything is read.

#include <ndrender/core/error.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace ndr {

// The size limits of each kind of input, chosen so that the largest scene the cost model allows
// still loads (scene_limits.h: 2²⁴ vertices in at most 64 dimensions).
inline constexpr std::uintmax_t kMaxSceneFileBytes = 256ull << 20;   // JSON scenes, keys, Gaussians
inline constexpr std::uintmax_t kMaxMeshFileBytes = 16ull << 30;     // OFF and point files
inline constexpr std::uintmax_t kMaxMatrixFileBytes = 256ull << 20;  // matrix text files
inline constexpr std::uintmax_t kMaxSampleFileBytes = 4ull << 30;    // experiment CSV files

// Throws InputError at `where` (the place that named the file; its file is `path` when empty) if
// the file is missing, unreadable, not a regular file, or larger than `max_bytes`; `what` says
// what kind of file it is, e.g. "OFF file".
std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            const SourceLocation& where = {},
                            std::uintmax_t max_bytes = kMaxSceneFileBytes);

// Why `path` cannot be read as the input `what` names ("OFF file"), checked before it is read, or
// nullopt when it is a regular file. `given` is the name as the scene wrote it when `path` is
// that name resolved against the scene file's folder. One message, ending with what was expected:
//   cannot find the OFF file 'a.off' (looked for 's/a.off'); expected an existing file, relative
//     to the scene file's folder
//   the OFF file 'fifo.off' is a FIFO, not a regular file; expected a file
//   the OFF file 'data' is a folder; expected a file
//   cannot open the OFF file 'a.off': Permission denied
// Names go into the message through printable().
std::optional<std::string> input_file_problem(const std::filesystem::path& path,
                                              const std::string& what,
                                              const std::string& given = {});

struct TextPosition {
  int line = 1;
  int column = 1;
};

// The position of text[byte] (0-based byte offset; offsets past the end give the end).
TextPosition text_position(std::string_view text, std::size_t byte);

}  // namespace ndr
