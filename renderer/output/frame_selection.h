#pragma once
// FrameSelection: which frames of an animation one process renders, and where each goes.
//
// The whole range is 0 … frame_count−1, narrowed by `--frames A-B` (inclusive), then split into
// N shards by `--shard I/N`: shard I renders the I-th, (I+N)-th, (I+2N)-th … frame of the narrowed
// range. When no --shard is given, SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT (relative to
// SLURM_ARRAY_TASK_MIN) choose it, so a Slurm job array needs no wrapper. Any N ≥ 1 is allowed;
// shards beyond the frame count are empty. Every frame belongs to exactly one shard.

#include <optional>
#include <string>
#include <vector>

namespace ndr {

struct FrameRange {
  int first = 0;  // inclusive
  int last = 0;   // inclusive
};

struct Shard {
  int index = 0;  // 0 ≤ index < count
  int count = 1;
};

// "A-B", "A-" (to the end) or "A" → a range; throws InputError (naming `option`) if malformed or
// outside 0 … frame_count−1.
FrameRange parse_frame_range(const std::string& text, int frame_count,
                             const std::string& option = "--frames");

// "I/N" → a shard; throws InputError if malformed or I ∉ [0, N).
Shard parse_shard(const std::string& text, const std::string& option = "--shard");

// The shard named by SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT and SLURM_ARRAY_TASK_MIN, if
// they are set; throws InputError if they are set but inconsistent.
std::optional<Shard> shard_from_environment();

// The frames this process renders, in increasing order.
std::vector<int> select_frames(int frame_count, const std::optional<FrameRange>& range,
                               const std::optional<Shard>& shard);

}  // namespace ndr
