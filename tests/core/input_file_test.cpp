#include <gtest/gtest.h>
#include <ndrender/core/input_file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace ndr {
namespace {

namespace fs = std::filesystem;

TEST(TextPosition, CountsLinesAndCodePoints) {
  const std::string text = "ab\n\xCE\xB8=1\n";  // "θ" is two bytes, one column
  EXPECT_EQ(text_position(text, 0).line, 1);
  EXPECT_EQ(text_position(text, 1).column, 2);
  EXPECT_EQ(text_position(text, 3).line, 2);
  EXPECT_EQ(text_position(text, 3).column, 1);
  EXPECT_EQ(text_position(text, 5).column, 2);  // '=' after θ
}

std::string error_of(const fs::path& path, std::uintmax_t max_bytes = kMaxSceneFileBytes) {
  try {
    read_input_file(path, "OFF file", SourceLocation{"scene.json", 3, 9, "/objects/0/shape/file"},
                    max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReadInputFile, MissingFileNamesThePlaceThatAskedForIt) {
  EXPECT_EQ(error_of("no/such/file.off"),
            "scene.json:3:9: /objects/0/shape/file: cannot find the OFF file 'no/such/file.off'; "
            "expected an existing file "
            "(relative paths are taken from the scene file's folder)");
}

class ReadInputFileOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ndr_input_file_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReadInputFileOnDisk, ReadsARegularFileWhole) {
  const fs::path p = dir_ / "a.off";
  std::ofstream(p, std::ios::binary) << std::string("OFF\n\0x", 6);
  EXPECT_EQ(read_input_file(p, "OFF file"), std::string("OFF\n\0x", 6));
}

TEST_F(ReadInputFileOnDisk, RefusesAFolderAFifoAndADeviceBeforeReading) {
  EXPECT_NE(error_of(dir_).find("is a folder; expected a file"), std::string::npos);
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO for reading would block until a writer came: the check must come first.
  EXPECT_NE(error_of(fifo).find("is a FIFO, not a regular file"), std::string::npos);
  EXPECT_NE(error_of("/dev/zero").find("is a device, not a regular file"), std::string::npos);
}

TEST_F(ReadInputFileOnDisk, RefusesAFileLargerThanItsLimitWithBothSizes) {
  const fs::path p = dir_ / "big.off";
  std::ofstream(p, std::ios::binary) << std::string(2048, 'x');
  EXPECT_EQ(read_input_file(p, "OFF file", {}, 2048).size(), 2048u);  // exactly at the limit
  EXPECT_NE(
      error_of(p, 2047).find("is 2048 bytes; expected at most 2047 bytes, the limit for OFF files"),
      std::string::npos);
}

TEST(ReadInputFile, RefusesANulInTheName) {
  EXPECT_NE(error_of(std::string("a\0b", 3)).find("NUL"), std::string::npos);
}

}  // namespace
}  // namespace ndr
