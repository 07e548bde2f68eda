#pragma once
// OutputFolder: the folder an output goes into, and the name it takes, checked before any work
// (a render's folder of frames, a still's or a video's folder, every AtomicFile's target).
//
//  - make_output_folder creates the folder and its parents if missing; it must then be a folder
//    this process may write into. The error says why not in the system's words: "Read-only file
//    system" (EROFS), "Permission denied" (EACCES), "Not a directory" (a file on the way), never
//    the ENOENT a later check of the missing folder would give;
//  - output_target_problem: a name an output may replace is missing or a regular file (rename(2)
//    replaces a file, and a symlink is replaced, never followed); a folder, FIFO, device or socket
//    there is refused up front ("is a folder"), not after the whole render at the rename.

#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

// Creates `dir` if missing. Throws OutputError naming `dir`: "cannot create <what>: <reason>"
// (the system's, or "a file of that name is in the way"), or "<what> is not writable: <reason>".
void make_output_folder(const std::filesystem::path& dir, const std::string& what);

// nullopt when `target` may be written (missing, a regular file or a symlink); else what it is:
// "is a folder", "is a FIFO", "is a device", "is a socket", "is not a regular file".
std::optional<std::string> output_target_problem(const std::filesystem::path& target);

// Throws OutputError naming `target` ("is a folder; expected a file name for <what>") when
// output_target_problem finds one.
void check_output_target(const std::filesystem::path& target, const std::string& what);

}  // namespace ndr
