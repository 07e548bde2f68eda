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

// A name of `bytes` bytes: a stem of 'n' (or a run of 3-byte "€" when `utf8`) and the extension.
std::string long_name(std::size_t bytes, const std::string& extension, bool utf8 = false) {
  std::string stem;
  while (stem.size() + extension.size() < bytes) {
    const bool three = utf8 && stem.size() + extension.size() + 3 <= bytes;
    stem += three ? "\xE2\x82\xAC" : "n";
  }
  return stem + extension;
}

// Every multi-byte sequence of `text` is complete (the names here hold only "€" and ASCII).
bool whole_utf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    if (c != 0xE2 || i + 3 > text.size() || text.compare(i, 3, "\xE2\x82\xAC") != 0) return false;
    i += 3;
  }
  return true;
}

TEST_F(AtomicFileTest, NamesUpTo255BytesAreWritable) {
  // The temporary is 12 bytes longer than its target: from 244 bytes on it takes the short form,
  // whose length is at most 255 and whose stem is cut on a UTF-8 boundary.
  for (const std::string& ext :
       {std::string(".png"), std::string(".mp4"), std::string(""), "." + std::string(40, 'e')}) {
    for (std::size_t bytes = 240; bytes <= kMaxNameBytes; ++bytes) {
      if (ext.size() + 1 > bytes) continue;
      for (bool utf8 : {false, true}) {
        const fs::path target = dir_ / long_name(bytes, ext, utf8);
        ASSERT_EQ(target.filename().string().size(), bytes);
        {
          AtomicFile f(target);
          const std::string temp = f.temp_path().filename().string();
          EXPECT_LE(temp.size(), kMaxNameBytes) << temp;
          EXPECT_EQ(temp.front(), '.');
          // Never half a UTF-8 sequence: the cut is before a lead byte.
          EXPECT_TRUE(whole_utf8(temp)) << bytes;
          const TemporaryName pattern = temporary_name_for(target);
          EXPECT_EQ(temp.substr(0, pattern.prefix.size()), pattern.prefix);
          f.write("x");
          f.commit();
        }
        EXPECT_EQ(contents_of(target), "x") << bytes << " bytes";
        fs::remove(target);
      }
    }
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicFileTest, LongNamesAlikeInTheirFirstBytesHaveTheirOwnTemporaries) {
  const std::string a = long_name(250, "a.png"), b = long_name(250, "b.png");
  const TemporaryName ta = temporary_name_for(dir_ / a), tb = temporary_name_for(dir_ / b);
  EXPECT_NE(ta.prefix, tb.prefix);
  EXPECT_EQ(ta.suffix, ".tmp.png");
  // A short name keeps the plain form.
  EXPECT_EQ(temporary_name_for(dir_ / "frame_0007.png").prefix, ".frame_0007.");
  EXPECT_EQ(temporary_name_for(dir_ / "frame_0007.png").suffix, ".tmp.png");
}

TEST_F(AtomicFileTest, ATargetThatIsAFolderIsRefusedUpFront) {
  fs::create_directories(dir_ / "d.mp4");
  try {
    AtomicFile f(dir_ / "d.mp4");
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.message(), "is a folder; expected a file name");
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

}  // namespace ndr
