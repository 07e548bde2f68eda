#pragma once
// StaleTemporaries: the temporary files an interrupted writer left beside an output. AtomicFile
// (core/atomic_file.h) writes DIR/frame_0007.png as DIR/.frame_0007.XXXXXX.tmp.png (XXXXXX: six
// random letters and digits; older versions used "<pid>.<n>", still recognised), and a name too
// long for that as DIR/.<stem cut>~<hash>.XXXXXX.tmp<ext> (temporary_name_for), then renames it
// into place; a process killed in between (a cancelled or pre-empted farm task, a SIGKILL while
// ffmpeg writes a video) leaves that temporary behind. The output itself is then simply missing,
// and a resumed run redoes it.
//
// Removing them is only safe when nothing is writing that output any more: in the farm scripts,
// at the start of the shard that owns the frame (two shards never share a frame) and in the
// assembly job that runs after every shard has ended.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

// The temporaries of the output file `target` (a frame as named by frame_path(), a video, a
// still), in name order: exactly the names AtomicFile gives a temporary of that target.
std::vector<std::filesystem::path> stale_temporaries(const std::filesystem::path& target);

// What a file name says when it is the name of one of AtomicFile's temporaries: the target's
// stem as it appears in the name (cut, with "~<hash>", in the long form) and its extension
// (".png"; empty when the long form left it out).
struct TemporaryOf {
  std::string stem;
  std::string extension;
};
std::optional<TemporaryOf> parse_temporary_name(const std::string& name);

}  // namespace ndr
