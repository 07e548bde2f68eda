#pragma once
// StaleTemporaries: the temporary files an interrupted writer left beside a frame. AtomicFile
// (core/atomic_file.h) writes DIR/frame_0007.png as DIR/.frame_0007.XXXXXX.tmp.png (XXXXXX: six
// random letters and digits; older versions used "<pid>.<n>", still recognised) and renames it
// into place; a process killed in between (a cancelled or pre-empted farm task) leaves that
// temporary behind. The frame itself is then simply missing, and a resumed run redoes it.
//
// Removing them is only safe when nothing is writing that frame any more: in the farm scripts,
// at the start of the shard that owns the frame (two shards never share a frame) and in the
// assembly job that runs after every shard has ended.

#include <filesystem>
#include <vector>

namespace ndr {

// The temporaries of the frame file `frame` (as named by frame_path()), in name order.
std::vector<std::filesystem::path> stale_temporaries(const std::filesystem::path& frame);

}  // namespace ndr
