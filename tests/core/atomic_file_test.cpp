#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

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
    std::ofstream(f.temp_path()) << "partial";
  }
  EXPECT_FALSE(fs::exists(dir_ / "b.png"));
  EXPECT_TRUE(fs::is_empty(dir_));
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
