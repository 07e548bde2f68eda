// Frame files (output/frame_files.h): their names, the default output folder, and the one check
// that `render --resume` and `frames --check` share.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/raster/framebuffer.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;

TEST(FramePath, IsDeterministicAndSortsInFrameOrder) {
  EXPECT_EQ(frame_path("out/a", 7, 12, "png"), fs::path("out/a/frame_0007.png"));
  EXPECT_EQ(frame_path("out/a", 7, 12, ".png"), fs::path("out/a/frame_0007.png"));
  EXPECT_EQ(frame_path("d", 0, 1, "png").filename(), "frame_0000.png");
  EXPECT_EQ(frame_path("d", 9999, 10000, "png").filename(), "frame_9999.png");
  // More than 10 000 frames: every name gets five digits, so they still sort.
  EXPECT_EQ(frame_path("d", 7, 10001, "png").filename(), "frame_00007.png");
  EXPECT_EQ(frame_path("d", 10000, 10001, "png").filename(), "frame_10000.png");
}

TEST(DefaultOutputFolder, IsOutSlashTheSceneName) {
  EXPECT_EQ(default_output_folder("paper_fig1"), fs::path("out/paper_fig1"));
  EXPECT_EQ(output_folder_or_default("", "a", "pov"), fs::path("out/a/pov"));
  EXPECT_EQ(output_folder_or_default("", "a"), fs::path("out/a"));
  EXPECT_EQ(output_folder_or_default("/tmp/x", "a", "pov"), fs::path("/tmp/x"));
}

TEST(DefaultOutputFolder, NeverLeavesOut) {
  // Whatever the scene parser lets through, the default folder is one component below out/.
  const std::vector<std::string> names{
      "", ".", "..", "../../x", "/tmp/x", "a/b", std::string("a\0b", 3)};
  for (const std::string& name : names) {
    try {
      default_output_folder(name);
      FAIL() << "accepted '" << printable(name) << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("pass -o DIR"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

class FrameFilesTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("ndr_frame_files_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A frame as ndrender writes it, with pixels that compress poorly (so a cut lands in the data).
  fs::path write_frame_file(const std::string& name, int w, int h, int bits = 8) {
    Framebuffer fb(w, h);
    fb.mark_dirty(0, 0, fb.width(), fb.height());  // written below, not drawn (framebuffer.h)
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        float* p = fb.pixel(x, y);
        const unsigned v = static_cast<unsigned>(x * 7919 + y * 104729) * 2654435761u;
        p[0] = float(v & 255) / 255.0f;
        p[1] = float((v >> 8) & 255) / 255.0f;
        p[2] = float((v >> 16) & 255) / 255.0f;
        p[3] = 1.0f;
      }
    }
    const fs::path p = dir_ / name;
    write_frame(fb, p, {ImageFormat::kPng, bits, false});
    return p;
  }

  fs::path cut(const fs::path& whole, const std::string& name, double keep) {
    std::ifstream in(whole, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes.substr(0, std::size_t(bytes.size() * keep));
    return p;
  }

  fs::path dir_;
};

TEST_F(FrameFilesTest, CompleteFrame) {
  for (int bits : {8, 16}) {
    const fs::path p =
        write_frame_file("frame_000" + std::to_string(bits / 8) + ".png", 32, 24, bits);
    EXPECT_TRUE(check_frame(p, {32, 24}).complete()) << check_frame(p, {32, 24}).describe();
    EXPECT_TRUE(frame_is_complete(p, {32, 24}));
  }
}

TEST_F(FrameFilesTest, MissingFrame) {
  const FrameReport r = check_frame(dir_ / "frame_0001.png", {32, 24});
  EXPECT_EQ(r.status, FrameStatus::kMissing);
  EXPECT_EQ(r.describe(), "missing");
}

TEST_F(FrameFilesTest, WrongSize) {
  const FrameReport r = check_frame(write_frame_file("frame_0002.png", 16, 24), {32, 24});
  EXPECT_EQ(r.status, FrameStatus::kWrongSize);
  EXPECT_EQ(r.describe(), "is 16×24 pixels, expected 32×24");
  EXPECT_EQ(check_frame(dir_ / "frame_0002.png", {32, 24}, FrameCheck::kHeaderOnly).status,
            FrameStatus::kWrongSize);
}

TEST_F(FrameFilesTest, TruncatedFrame) {
  // The header survives, the pixel data does not: only decoding every row finds it. The header-only
  // check is fooled, which is why --resume and frames --check both decode fully.
  for (int bits : {8, 16}) {
    const fs::path whole = write_frame_file("whole.png", 64, 64, bits);
    for (double keep : {0.5, 0.9, 0.999}) {
      const fs::path p = cut(whole, "frame_0003.png", keep);
      const FrameReport r = check_frame(p, {64, 64});
      EXPECT_EQ(r.status, FrameStatus::kUndecodable) << bits << " " << keep << " " << r.describe();
      EXPECT_FALSE(frame_is_complete(p, {64, 64}));
      EXPECT_EQ(r.describe().find('\n'), std::string::npos) << r.describe();
      EXPECT_TRUE(check_frame(p, {64, 64}, FrameCheck::kHeaderOnly).complete()) << keep;
    }
  }
}

TEST_F(FrameFilesTest, EmptyFileAndNotAnImage) {
  const fs::path empty = dir_ / "frame_0004.png";
  std::ofstream(empty).close();
  EXPECT_EQ(check_frame(empty, {32, 24}).status, FrameStatus::kUnreadable);
  const fs::path text = dir_ / "frame_0005.png";
  std::ofstream(text) << "not a png";
  const FrameReport r = check_frame(text, {32, 24});
  EXPECT_EQ(r.status, FrameStatus::kUnreadable);
  EXPECT_EQ(r.describe().rfind("cannot be read: ", 0), 0u) << r.describe();
  EXPECT_EQ(r.describe().find('\n'), std::string::npos) << r.describe();
}

// A failed EXR write comes back from the image I/O module (encode/image_io.h) as the
// OutputError it was, its parts intact: a path with ": " in it stays the path.
TEST_F(FrameFilesTest, AFailedExrWriteKeepsThePathApartFromTheMessage) {
  const fs::path target = dir_ / "a: b" / "frame_0000.exr";  // the folder does not exist
  try {
    write_frame(Framebuffer(8, 6, true), target, {ImageFormat::kExr, 32, false});
    FAIL() << "expected an OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.path(), target.string());
    EXPECT_EQ(e.message(), "folder '" + (dir_ / "a: b").string() + "' does not exist");
    EXPECT_EQ(std::string(e.what()), e.path() + ": " + e.message());
  }
}

TEST_F(FrameFilesTest, FolderAtAFramesName) {
  fs::create_directories(dir_ / "frame_0006.png");
  EXPECT_EQ(check_frame(dir_ / "frame_0006.png", {32, 24}).status, FrameStatus::kUnreadable);
}

TEST_F(FrameFilesTest, DamagedDataOfTheRightLength) {
  // The file is whole and its CRCs are right, but the image data is not: a frame written by a
  // faulty disk or tool. The check finds it without libpng (encode/png_structure.h), so no
  // "libpng error" line reaches stderr (the CLI test FramesCheckDamagedPng checks that).
  const fs::path whole = write_frame_file("frame_0007.png", 64, 64);
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  const std::uint32_t length = (std::uint32_t(std::uint8_t(bytes[idat - 4])) << 24) |
                               (std::uint32_t(std::uint8_t(bytes[idat - 3])) << 16) |
                               (std::uint32_t(std::uint8_t(bytes[idat - 2])) << 8) |
                               std::uint32_t(std::uint8_t(bytes[idat - 1]));
  for (std::size_t i = idat + 4 + length / 2; i < idat + 4 + length / 2 + 8; ++i) bytes[i] ^= 0x5a;
  const std::uint32_t crc = static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + idat), length + 4));
  for (int k = 0; k < 4; ++k) bytes[idat + 4 + length + k] = char((crc >> (24 - 8 * k)) & 255);
  std::ofstream(whole, std::ios::binary) << bytes;
  const FrameReport r = check_frame(whole, {64, 64});
  EXPECT_EQ(r.status, FrameStatus::kUndecodable) << r.describe();
  EXPECT_EQ(r.describe().rfind("cannot be decoded: the image data is corrupt", 0), 0u)
      << r.describe();
}

// A PNG of w × h zero pixels of any colour type and depth, built by hand (a palette of one entry
// for colour type 3), with `after` appended after IEND.
std::string png_of(int w, int h, int bits, int colour_type, const std::string& after = "") {
  const auto be32 = [](std::uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    const std::string body = type + data;
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
    return be32(static_cast<std::uint32_t>(data.size())) + body + be32(crc);
  };
  const int channels = colour_type == 2 ? 3 : colour_type == 6 ? 4 : colour_type == 4 ? 2 : 1;
  const std::size_t row = 1 + (std::size_t(w) * channels * bits + 7) / 8;
  const std::string raw(row * std::size_t(h), '\0');
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(size, '\0');
  compress(reinterpret_cast<Bytef*>(packed.data()), &size,
           reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()));
  packed.resize(size);
  std::string ihdr = be32(std::uint32_t(w)) + be32(std::uint32_t(h));
  ihdr += {char(bits), char(colour_type), 0, 0, 0};
  std::string png = "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr);
  if (colour_type == 3) png += chunk("PLTE", std::string(3, '\0'));
  return png + chunk("IDAT", packed) + chunk("IEND", "") + after;
}

TEST_F(FrameFilesTest, OnlyTheKindOfPngTheRenderWritesIsComplete) {
  const struct {
    int bits, colour_type;
    ExpectedFrame expected;
    std::string problem;  // "" when complete
  } cases[] = {
      {8, 2, {32, 24, 8, 3}, ""},
      {8, 6, {32, 24, 8, 4}, ""},
      {16, 2, {32, 24, 16, 3}, ""},
      {16, 6, {32, 24}, ""},  // any depth and channels of RGB or RGBA
      {8, 0, {32, 24, 8, 3}, "is a grey PNG at 8 bits, expected RGB at 8 bits"},
      {8, 0, {32, 24}, "is a grey PNG at 8 bits, expected RGB or RGBA at 8 or 16 bits"},
      {8, 3, {32, 24, 8, 3}, "is a palette PNG at 8 bits, expected RGB at 8 bits"},
      {4, 3, {32, 24}, "is a palette PNG at 4 bits, expected RGB or RGBA at 8 or 16 bits"},
      {8, 4, {32, 24, 8, 4}, "is a grey + alpha PNG at 8 bits, expected RGBA at 8 bits"},
      {16, 2, {32, 24, 8, 3}, "is an RGB PNG at 16 bits, expected RGB at 8 bits"},
      {8, 6, {32, 24, 8, 3}, "is an RGBA PNG at 8 bits, expected RGB at 8 bits"},
      {8, 2, {32, 24, 16, 3}, "is an RGB PNG at 8 bits, expected RGB at 16 bits"},
  };
  for (const auto& c : cases) {
    const fs::path p = dir_ / "frame_0000.png";
    std::ofstream(p, std::ios::binary | std::ios::trunc) << png_of(32, 24, c.bits, c.colour_type);
    const FrameReport r = check_frame(p, c.expected);
    EXPECT_EQ(r.complete() ? "" : r.describe(), c.problem) << c.bits << " " << c.colour_type;
    if (!c.problem.empty()) EXPECT_EQ(r.status, FrameStatus::kWrongType);
    EXPECT_EQ(frame_is_complete(p, c.expected), c.problem.empty());
  }
}

TEST_F(FrameFilesTest, BytesAfterIendAreNotAFrame) {
  const fs::path p = dir_ / "frame_0001.png";
  for (const std::string& after :
       {std::string(1, '\0'), std::string("junk"), std::string(4096, 'x')}) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << png_of(32, 24, 8, 2, after);
    const FrameReport r = check_frame(p, {32, 24, 8, 3});
    EXPECT_EQ(r.status, FrameStatus::kUndecodable);
    EXPECT_EQ(r.describe().rfind("cannot be decoded: " + std::to_string(after.size()) +
                                     " bytes follow its IEND chunk",
                                 0),
              0u)
        << r.describe();
  }
  // A frame as the render writes it has nothing after IEND.
  const fs::path written = write_frame_file("frame_0002.png", 32, 24);
  EXPECT_TRUE(frame_is_complete(written, {32, 24, 8, 3}));
}

}  // namespace
}  // namespace ndr
