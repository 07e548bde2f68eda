// FrameSelection (frame_selection.h): parsing --frames / --shard, reading a Slurm array task's
// shard from the environment, and the round-robin split of a frame range into shards.
#include <ndrender/core/error.h>
#include <ndrender/output/frame_selection.h>

#include <charconv>
#include <cstdlib>
#include <limits>
#include <system_error>

namespace ndr {
namespace {

// A whole decimal integer with nothing around it ("-3" parses; "3 ", "+3", "3a", "" do not).
std::optional<long long> parse_integer(std::string_view text) {
  long long value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::string quoted(const std::string& text) { return "'" + text + "'"; }

// An environment variable as an integer; nullopt when unset. Set but not an integer → InputError.
std::optional<long long> env_integer(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr) return std::nullopt;
  const std::optional<long long> parsed = parse_integer(value);
  if (!parsed) {
    throw InputError(std::string(name) + "=" + quoted(value) + ": expected an integer");
  }
  return parsed;
}

}  // namespace

FrameRange parse_frame_range(const std::string& text, int frame_count, const std::string& option) {
  const std::string expected = "expected A-B, A- or A with 0 ≤ A ≤ B ≤ " +
                               std::to_string(frame_count - 1) + " (the scene has " +
                               std::to_string(frame_count) + " frames)";
  // A leading '-' is a negative first frame, not the separator: search from the second character.
  const std::size_t dash = text.size() > 1 ? text.find('-', 1) : std::string::npos;
  const std::string first_text = text.substr(0, dash);
  const std::optional<long long> first = parse_integer(first_text);
  std::optional<long long> last = first;
  if (dash != std::string::npos) {
    const std::string last_text = text.substr(dash + 1);
    // "A-": from A to the end of the animation.
    last = last_text.empty() ? std::optional<long long>(frame_count - 1) : parse_integer(last_text);
  }
  if (!first || !last) throw InputError(option + " " + quoted(text) + ": " + expected);
  if (*first < 0 || *first > *last || *last >= frame_count) {
    throw InputError(option + " " + quoted(text) + ": frames out of range; " + expected);
  }
  return FrameRange{static_cast<int>(*first), static_cast<int>(*last)};
}

Shard parse_shard(const std::string& text, const std::string& option) {
  const std::string expected = "expected I/N with whole numbers 0 ≤ I < N, e.g. 0/4";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError(option + " " + quoted(text) + ": " + expected);
  const std::optional<long long> index = parse_integer(text.substr(0, slash));
  const std::optional<long long> count = parse_integer(text.substr(slash + 1));
  if (!index || !count) throw InputError(option + " " + quoted(text) + ": " + expected);
  if (*count < 1 || *count > std::numeric_limits<int>::max()) {
    throw InputError(option + " " + quoted(text) + ": the shard count N must be at least 1; " +
                     expected);
  }
  if (*index < 0 || *index >= *count) {
    throw InputError(option + " " + quoted(text) + ": the shard index I must be in 0 … N−1; " +
                     expected);
  }
  return Shard{static_cast<int>(*index), static_cast<int>(*count)};
}

std::optional<Shard> shard_from_environment() {
  const std::optional<long long> id = env_integer("SLURM_ARRAY_TASK_ID");
  // Not inside a Slurm job array: the caller renders the whole range.
  if (!id) return std::nullopt;
  const std::optional<long long> min = env_integer("SLURM_ARRAY_TASK_MIN");
  const std::optional<long long> max = env_integer("SLURM_ARRAY_TASK_MAX");
  const std::optional<long long> step = env_integer("SLURM_ARRAY_TASK_STEP");
  std::optional<long long> count = env_integer("SLURM_ARRAY_TASK_COUNT");
  const long long base = min.value_or(0);
  const long long stride = step.value_or(1);
  if (stride < 1) {
    throw InputError("SLURM_ARRAY_TASK_STEP=" + std::to_string(stride) + ": expected at least 1");
  }
  // Slurm before 18.08 set no SLURM_ARRAY_TASK_COUNT; derive it from MIN, MAX and STEP.
  if (!count && max) count = (*max - base) / stride + 1;
  if (!count) {
    throw InputError(
        "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not; pass --shard I/N");
  }
  const std::string state = "SLURM_ARRAY_TASK_ID=" + std::to_string(*id) +
                            " SLURM_ARRAY_TASK_MIN=" + std::to_string(base) +
                            " SLURM_ARRAY_TASK_STEP=" + std::to_string(stride) +
                            " SLURM_ARRAY_TASK_COUNT=" + std::to_string(*count);
  // An id list such as --array=1,5,6 has no uniform step; the index would not be well defined.
  if (*id < base || (*id - base) % stride != 0) {
    throw InputError(
        state + ": the task id is not MIN + k·STEP; submit --array=0-(N-1) or pass --shard I/N");
  }
  const long long index = (*id - base) / stride;
  if (*count < 1 || index >= *count || *count > std::numeric_limits<int>::max()) {
    throw InputError(state + ": the task index is not below the task count; pass --shard I/N");
  }
  return Shard{static_cast<int>(index), static_cast<int>(*count)};
}

std::vector<int> select_frames(int frame_count, const std::optional<FrameRange>& range,
                               const std::optional<Shard>& shard) {
  if (frame_count < 1) {
    throw InputError("frame count " + std::to_string(frame_count) + ": expected at least 1 frame");
  }
  const FrameRange r = range.value_or(FrameRange{0, frame_count - 1});
  if (r.first < 0 || r.first > r.last || r.last >= frame_count) {
    throw InputError("frames " + std::to_string(r.first) + "-" + std::to_string(r.last) +
                     ": out of range; expected 0 ≤ A ≤ B ≤ " + std::to_string(frame_count - 1));
  }
  const Shard s = shard.value_or(Shard{0, 1});
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw InputError("shard " + std::to_string(s.index) + "/" + std::to_string(s.count) +
                     ": expected 0 ≤ I < N");
  }
  // Round robin: shard I takes the I-th, (I+N)-th, … frame of the range, so every frame has
  // exactly one shard ((frame − first) mod N) and shards past the frame count are empty.
  std::vector<int> frames;
  for (long long f = static_cast<long long>(r.first) + s.index; f <= r.last; f += s.count) {
    frames.push_back(static_cast<int>(f));
  }
  return frames;
}

}  // namespace ndr
