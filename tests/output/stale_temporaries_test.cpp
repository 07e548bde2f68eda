#include <gtest/gtest.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/stale_temporaries.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace ndr {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::path(testing::TempDir()) / ("ndr_farm_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

TEST(StaleTemporaries, FindsWhatAnUncommittedAtomicFileLeaves) {
  const fs::path dir = fresh_dir("atomic");
  const fs::path frame = frame_path(dir, 7, 12, "png");
  AtomicFile file(frame);  // a writer killed before commit(): the destructor never runs
  const std::vector<fs::path> found = stale_temporaries(frame);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], file.temp_path());
  fs::remove_all(dir);
}

TEST(StaleTemporaries, IgnoresOtherFramesAndOtherFiles) {
  const fs::path dir = fresh_dir("others");
  const fs::path frame = dir / "frame_0007.png";
  touch(frame);                               // the finished frame itself
  touch(dir / ".frame_0007.123.0.tmp.png");   // ours
  touch(dir / ".frame_0007.456.3.tmp.png");   // ours, another attempt
  touch(dir / ".frame_0007.Ab3xZ9.tmp.png");  // ours, mkstemp's name
  touch(dir / ".frame_0007.Ab3xZ.tmp.png");   // five characters: not mkstemp's
  touch(dir / ".frame_0007.Ab-xZ9.tmp.png");  // not a letter or digit
  touch(dir / ".frame_0017.123.0.tmp.png");   // another frame
  touch(dir / ".frame_00070.123.0.tmp.png");  // another frame whose name starts alike
  touch(dir / ".frame_0007.x.0.tmp.png");     // not AtomicFile's pattern
  touch(dir / ".frame_0007.123.0.tmp.exr");   // another format
  touch(dir / "frame_0007.png.tmp");
  const std::vector<fs::path> found = stale_temporaries(frame);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].filename(), ".frame_0007.123.0.tmp.png");
  EXPECT_EQ(found[1].filename(), ".frame_0007.456.3.tmp.png");
  EXPECT_EQ(found[2].filename(), ".frame_0007.Ab3xZ9.tmp.png");
  fs::remove_all(dir);
}

TEST(StaleTemporaries, FindsTheShortFormOfALongName) {
  const fs::path dir = fresh_dir("long");
  const fs::path video = dir / (std::string(248, 'v') + ".mp4");   // 252 bytes
  const fs::path other = dir / (std::string(247, 'v') + "w.mp4");  // alike in its first 247
  AtomicFile file(video);
  AtomicFile other_file(other);
  ASSERT_NE(file.temp_path().filename().string().find('~'), std::string::npos);
  EXPECT_EQ(stale_temporaries(video), std::vector<fs::path>{file.temp_path()});
  EXPECT_EQ(stale_temporaries(other), std::vector<fs::path>{other_file.temp_path()});
  // parse_temporary_name sees both forms as temporaries, of a video.
  for (const fs::path& temp : {file.temp_path(), other_file.temp_path()}) {
    const auto of = parse_temporary_name(temp.filename().string());
    ASSERT_TRUE(of) << temp;
    EXPECT_EQ(of->extension, ".mp4");
  }
  fs::remove_all(dir);
}

TEST(StaleTemporaries, ParsesTheNamesOfEveryForm) {
  const auto of = [](const std::string& name) {
    const auto t = parse_temporary_name(name);
    return t ? t->stem + "|" + t->extension : std::string("-");
  };
  EXPECT_EQ(of(".frame_0007.Ab3xZ9.tmp.png"), "frame_0007|.png");
  EXPECT_EQ(of(".frame_0007.123.4.tmp.png"), "frame_0007|.png");
  EXPECT_EQ(of(".my.clip.Ab3xZ9.tmp.webm"), "my.clip|.webm");
  EXPECT_EQ(of(".notes.Ab3xZ9.tmp"), "notes|");
  EXPECT_EQ(of(".frame_0007.Ab3xZ.tmp.png"), "-");
  EXPECT_EQ(of("frame_0007.Ab3xZ9.tmp.png"), "-");
  EXPECT_EQ(of(".frame_0007.Ab3xZ9.png"), "-");
  EXPECT_EQ(of(".Ab3xZ9.tmp.png"), "-");
}

TEST(StaleTemporaries, MissingFolderHasNone) {
  EXPECT_TRUE(stale_temporaries("/nonexistent/ndr/frame_0000.png").empty());
}

}  // namespace
}  // namespace ndr
