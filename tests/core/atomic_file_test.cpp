#include <gtest/gtest.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "file_size_limit.h"

namespace ndr {
namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ndr_atomic_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, CommitMovesIntoPlace) {
  write_file_atomically(dir_ / "a.txt", "hello");
  std::ifstream in(dir_ / "a.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, AbandonedFileLeavesNothing) {
  {
    AtomicFile f(dir_ / "b.png");
    EXPECT_EQ(f.temp_path().extension(), ".png");
    f.write("partial");
    EXPECT_TRUE(fs::is_regular_file(f.temp_path()));
  }
  EXPECT_FALSE(fs::exists(dir_ / "b.png"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

std::string contents_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(AtomicFileTest, TemporaryIsCreatedExclusivelyUnderAnUnpredictableName) {
  // ".<stem>.XXXXXX.tmp<ext>" with six random characters: every file gets a fresh name, even
  // for one target in one process (the old names, ".<stem>.<pid>.<n>.tmp<ext>", could be guessed).
  std::set<std::string> names;
  for (int i = 0; i < 20; ++i) {
    AtomicFile f(dir_ / "frame_0000.png");
    const std::string name = f.temp_path().filename().string();
    EXPECT_TRUE(name.starts_with(".frame_0000.") && name.ends_with(".tmp.png")) << name;
    EXPECT_EQ(name.size(), std::string(".frame_0000.XXXXXX.tmp.png").size()) << name;
    EXPECT_EQ(name.find(std::to_string(::getpid())), std::string::npos) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 20u);
}

TEST_F(AtomicFileTest, ModeIs0644LessTheUmask) {
  for (mode_t mask : {mode_t(022), mode_t(077), mode_t(002)}) {
    const mode_t old = ::umask(mask);
    fs::path target = dir_ / std::to_string(mask);
    target += ".txt";
    write_file_atomically(target, "x");
    ::umask(old);
    struct stat st {};
    ASSERT_EQ(::stat(target.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0644 & ~mask) << std::oct << mask;
  }
}

TEST_F(AtomicFileTest, NeverFollowsAPlantedSymlink) {
  // Symlinks planted at every name the old scheme would have used for this process, and at the
  // target itself: the victim keeps its bytes, and the target becomes our regular file (rename
  // replaces the link, it does not write through it).
  const fs::path victim = dir_ / "victim";
  std::ofstream(victim) << "DATA";
  for (int n = 0; n < 200; ++n) {
    fs::create_symlink(
        victim, dir_ / (".f." + std::to_string(::getpid()) + "." + std::to_string(n) + ".tmp.txt"));
  }
  fs::create_symlink(victim, dir_ / "f.txt");
  write_file_atomically(dir_ / "f.txt", "ours");
  EXPECT_EQ(contents_of(victim), "DATA");
  EXPECT_FALSE(fs::is_symlink(dir_ / "f.txt"));
  EXPECT_EQ(contents_of(dir_ / "f.txt"), "ours");
}

TEST_F(AtomicFileTest, FailedWriteIsAnOutputErrorAndLeavesNothing) {
  const fs::path target = dir_ / "big.csv";
  std::ofstream(target) << "old";
  try {
    const test::FileSizeLimit limit(1000);
    write_file_atomically(target, std::string(5000, 'x'));
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.code(), ExitCode::kOutputFailed);
    EXPECT_EQ(std::string(e.what()).rfind(target.string() + ": write failed: ", 0), 0u) << e.what();
  }
  EXPECT_EQ(contents_of(target), "old");  // the old file is untouched
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, MissingFolderIsAnOutputError) {
  try {
    AtomicFile f(dir_ / "no" / "such" / "c.png");
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    EXPECT_EQ(e.code(), ExitCode::kOutputFailed);
  }
}

}  // namespace ndr
