#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/frame_selection.h>

#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ndr {
namespace {

// Sets (or, for nullptr, unsets) the SLURM_ARRAY_* variables for one test and restores them after.
class SlurmEnvironment {
 public:
  SlurmEnvironment(const char* id, const char* count, const char* min = nullptr,
                   const char* max = nullptr, const char* step = nullptr) {
    set("SLURM_ARRAY_TASK_ID", id);
    set("SLURM_ARRAY_TASK_COUNT", count);
    set("SLURM_ARRAY_TASK_MIN", min);
    set("SLURM_ARRAY_TASK_MAX", max);
    set("SLURM_ARRAY_TASK_STEP", step);
  }
  ~SlurmEnvironment() {
    for (const auto& [name, old] : saved_) {
      if (old) {
        setenv(name.c_str(), old->c_str(), 1);
      } else {
        unsetenv(name.c_str());
      }
    }
  }
  SlurmEnvironment(const SlurmEnvironment&) = delete;
  SlurmEnvironment& operator=(const SlurmEnvironment&) = delete;

 private:
  void set(const std::string& name, const char* value) {
    const char* old = std::getenv(name.c_str());
    saved_[name] = old ? std::optional<std::string>(old) : std::nullopt;
    if (value) {
      setenv(name.c_str(), value, 1);
    } else {
      unsetenv(name.c_str());
    }
  }
  std::map<std::string, std::optional<std::string>> saved_;
};

// Checks the central promise: over shards 0 … N−1, every frame of the range comes exactly once,
// nothing outside it comes at all, and each shard's frames are increasing and spaced N apart.
void expect_exact_cover(int frame_count, const std::optional<FrameRange>& range, int n) {
  const int first = range ? range->first : 0;
  const int last = range ? range->last : frame_count - 1;
  std::map<int, int> times_seen;
  for (int i = 0; i < n; ++i) {
    const std::vector<int> frames = select_frames(frame_count, range, Shard{i, n});
    for (std::size_t k = 0; k < frames.size(); ++k) {
      ++times_seen[frames[k]];
      EXPECT_EQ(frames[k], first + i + static_cast<int>(k) * n)
          << "shard " << i << "/" << n << " frame #" << k;
    }
    // Shards past the number of frames in the range have nothing to do.
    if (i > last - first) {
      EXPECT_TRUE(frames.empty()) << "shard " << i << "/" << n;
    }
  }
  ASSERT_EQ(static_cast<int>(times_seen.size()), last - first + 1)
      << frame_count << " frames, range " << first << "-" << last << ", N=" << n;
  for (const auto& [frame, count] : times_seen) {
    EXPECT_GE(frame, first);
    EXPECT_LE(frame, last);
    EXPECT_EQ(count, 1) << "frame " << frame << " with N=" << n;
  }
}

TEST(SelectFrames, ShardsCoverEveryFrameExactlyOnce) {
  for (int frame_count : {1, 2, 3, 7, 10, 12, 31}) {
    for (int n = 1; n <= frame_count + 3; ++n) expect_exact_cover(frame_count, std::nullopt, n);
  }
}

TEST(SelectFrames, ShardsCoverANarrowedRangeExactlyOnce) {
  for (const FrameRange range : {FrameRange{0, 0}, FrameRange{3, 3}, FrameRange{2, 9},
                                 FrameRange{5, 11}, FrameRange{0, 11}}) {
    const int frames_in_range = range.last - range.first + 1;
    for (int n = 1; n <= frames_in_range + 3; ++n) expect_exact_cover(12, range, n);
  }
}

TEST(SelectFrames, NoShardMeansTheWholeRange) {
  EXPECT_EQ(select_frames(4, std::nullopt, std::nullopt), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(select_frames(10, FrameRange{7, 9}, std::nullopt), (std::vector<int>{7, 8, 9}));
}

TEST(SelectFrames, ShardTakesEveryNthFrameOfTheRange) {
  EXPECT_EQ(select_frames(10, std::nullopt, Shard{1, 4}), (std::vector<int>{1, 5, 9}));
  // The stride starts at the range's first frame, not at frame 0.
  EXPECT_EQ(select_frames(10, FrameRange{3, 9}, Shard{1, 3}), (std::vector<int>{4, 7}));
  EXPECT_TRUE(select_frames(3, std::nullopt, Shard{5, 6}).empty());
}

TEST(SelectFrames, RejectsInconsistentArguments) {
  EXPECT_THROW(select_frames(0, std::nullopt, std::nullopt), InputError);
  EXPECT_THROW(select_frames(10, FrameRange{5, 10}, std::nullopt), InputError);
  EXPECT_THROW(select_frames(10, FrameRange{6, 5}, std::nullopt), InputError);
  EXPECT_THROW(select_frames(10, std::nullopt, Shard{4, 4}), InputError);
  EXPECT_THROW(select_frames(10, std::nullopt, Shard{0, 0}), InputError);
}

TEST(ParseShard, AcceptsIndexOverCount) {
  const Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(parse_shard("0/1").count, 1);
}

// The message must be one line that names the option and what was given.
void expect_one_line_input_error(const std::function<void()>& call, const std::string& needle) {
  try {
    call();
    ADD_FAILURE() << "no InputError for " << needle;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
  }
}

TEST(ParseShard, RejectsMalformedText) {
  for (const std::string text : {"3/2", "2/2", "a/b", "-1/4", "1/0", "1/-3", "4", "", "/4", "1/",
                                 "1/4/2", " 1/4", "1/4 ", "+1/4", "1.5/4", "99999999999/4"}) {
    expect_one_line_input_error([&] { parse_shard(text, "--shard"); }, "--shard '" + text + "'");
  }
}

TEST(ParseFrameRange, AcceptsTheThreeForms) {
  FrameRange r = parse_frame_range("2-5", 10);
  EXPECT_EQ(r.first, 2);
  EXPECT_EQ(r.last, 5);
  r = parse_frame_range("7-", 10);
  EXPECT_EQ(r.first, 7);
  EXPECT_EQ(r.last, 9);
  r = parse_frame_range("4", 10);
  EXPECT_EQ(r.first, 4);
  EXPECT_EQ(r.last, 4);
  r = parse_frame_range("0-9", 10);
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.last, 9);
}

TEST(ParseFrameRange, RejectsMalformedOrOutOfRangeText) {
  for (const std::string text : {"", "-", "a-b", "1-x", "5-3", "0-10", "10", "10-", "-1", "-1-4",
                                 "1--4", "1-2-3", " 1-2", "1-2 ", "3-+4"}) {
    expect_one_line_input_error([&] { parse_frame_range(text, 10, "--frames"); },
                                "--frames '" + text + "'");
  }
}

TEST(ShardFromEnvironment, AbsentOutsideAJobArray) {
  SlurmEnvironment env(nullptr, nullptr);
  EXPECT_FALSE(shard_from_environment().has_value());
}

TEST(ShardFromEnvironment, ReadsTaskIdRelativeToMin) {
  {
    SlurmEnvironment env("2", "4", "0", "3");
    const std::optional<Shard> s = shard_from_environment();
    ASSERT_TRUE(s);
    EXPECT_EQ(s->index, 2);
    EXPECT_EQ(s->count, 4);
  }
  {
    // --array=1-4: task 1 is shard 0.
    SlurmEnvironment env("1", "4", "1", "4");
    const std::optional<Shard> s = shard_from_environment();
    ASSERT_TRUE(s);
    EXPECT_EQ(s->index, 0);
    EXPECT_EQ(s->count, 4);
  }
  {
    // --array=10-16:3 → ids 10, 13, 16; id 16 is shard 2 of 3.
    SlurmEnvironment env("16", "3", "10", "16", "3");
    const std::optional<Shard> s = shard_from_environment();
    ASSERT_TRUE(s);
    EXPECT_EQ(s->index, 2);
    EXPECT_EQ(s->count, 3);
  }
  {
    // Old Slurm without SLURM_ARRAY_TASK_COUNT: the count comes from MIN and MAX.
    SlurmEnvironment env("3", nullptr, "0", "5");
    const std::optional<Shard> s = shard_from_environment();
    ASSERT_TRUE(s);
    EXPECT_EQ(s->index, 3);
    EXPECT_EQ(s->count, 6);
  }
}

TEST(ShardFromEnvironment, RejectsInconsistentVariables) {
  {
    SlurmEnvironment env("x", "4");
    expect_one_line_input_error([] { shard_from_environment(); }, "SLURM_ARRAY_TASK_ID");
  }
  {
    SlurmEnvironment env("5", "4", "0", "5");  // an id list like --array=0,5 with 4 tasks
    expect_one_line_input_error([] { shard_from_environment(); }, "SLURM_ARRAY_TASK_COUNT=4");
  }
  {
    SlurmEnvironment env("0", "4", "1");
    expect_one_line_input_error([] { shard_from_environment(); }, "SLURM_ARRAY_TASK_MIN=1");
  }
  {
    SlurmEnvironment env("3", nullptr);
    expect_one_line_input_error([] { shard_from_environment(); }, "--shard");
  }
}

TEST(FramePath, TwoShardsNeverShareAFile) {
  // Distinct frames → distinct names, and every shard's frames are distinct (exact cover above),
  // so no two shards write one file.
  constexpr int kFrames = 23;
  std::set<std::filesystem::path> names;
  for (int i = 0; i < 5; ++i) {
    for (int f : select_frames(kFrames, std::nullopt, Shard{i, 5})) {
      EXPECT_TRUE(names.insert(frame_path("o", f, kFrames, "png")).second) << f;
    }
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kFrames));
}

}  // namespace
}  // namespace ndr
