// video_container_problem: a whole video passes, and one that is not whole is refused with its
// reason, for hand-made containers (every cut of them) and for real ffmpeg output (mp4, webm,
// mov, GIF) cut at many places, the way a full disk or a killed writer leaves it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <ndrender/encode/video_container.h>
#include <ndrender/encode/video_encoder.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;
using Bytes = std::string;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::path(testing::TempDir()) / ("ndr_video_container_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// The problem with `bytes` as a file of `format` ("" when it is whole), read from a memory file.
std::string problem(const Bytes& bytes, VideoFormat format) {
  const int fd = ::memfd_create("ndr_video_container_test", MFD_CLOEXEC);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  const std::string text = video_container_problem(fd, format).value_or("");
  ::close(fd);
  return text;
}

Bytes be32(std::uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }
Bytes box(const std::string& type, const Bytes& payload) {
  return be32(static_cast<std::uint32_t>(8 + payload.size())) + type + payload;
}
Bytes mp4(bool faststart = false) {
  const Bytes moov = box("moov", box("mvhd", Bytes(100, '\0')));
  const Bytes mdat = box("mdat", Bytes(300, 'x'));
  return box("ftyp", "isom" + be32(512)) + (faststart ? moov + mdat : mdat + moov);
}

// An EBML element with a 1-byte (or, for `eight`, an 8-byte) size.
Bytes element(std::uint32_t id, const Bytes& data, bool eight = false) {
  Bytes out;
  for (int shift = 24; shift >= 0; shift -= 8) {
    if ((id >> shift) != 0) out += char((id >> shift) & 0xFF);
  }
  if (eight) {
    out += char(0x01);
    for (int shift = 48; shift >= 0; shift -= 8) out += char((data.size() >> shift) & 0xFF);
  } else {
    out += char(0x80 | data.size());
  }
  return out + data;
}
Bytes webm(const Bytes& segment_size_override = "") {
  const Bytes header = element(0x1A45DFA3, element(0x4282, "webm"));
  const Bytes content = element(0x1549A966, Bytes(10, 'i')) + element(0x1654AE6B, Bytes(20, 't')) +
                        element(0x1F43B675, Bytes(100, 'c')) + element(0x1C53BB6B, Bytes(8, 'q'));
  Bytes segment = element(0x18538067, content, true);
  if (!segment_size_override.empty()) segment.replace(4, 8, segment_size_override);
  return header + segment;
}

Bytes gif(bool with_image = true) {
  Bytes g = "GIF89a";
  g += Bytes{4, 0, 3, 0, char(0x80), 0, 0};  // 4×3, a global palette of 2 colours
  g += Bytes(6, 'p');
  g += Bytes{0x21, char(0xF9), 4, 0, 10, 0, 0, 0};  // graphic control extension
  if (with_image) {
    g += Bytes{0x2C, 0, 0, 0, 0, 4, 0, 3, 0, 0};  // image descriptor, no local palette
    g += Bytes{2, 3, 'a', 'b', 'c', 0};           // LZW size, one sub-block, terminator
  }
  return g + char(0x3B);
}

TEST(VideoContainer, WholeContainersPass) {
  EXPECT_EQ(problem(mp4(), VideoFormat::kMp4), "");
  EXPECT_EQ(problem(mp4(true), VideoFormat::kMp4), "");
  EXPECT_EQ(problem(mp4(), VideoFormat::kMov), "");
  EXPECT_EQ(problem(webm(), VideoFormat::kWebm), "");
  EXPECT_EQ(problem(gif(), VideoFormat::kGif), "");
}

TEST(VideoContainer, EveryCutIsFound) {
  for (const auto& [bytes, format] :
       {std::pair{mp4(), VideoFormat::kMp4}, std::pair{mp4(true), VideoFormat::kMp4},
        std::pair{webm(), VideoFormat::kWebm}, std::pair{gif(), VideoFormat::kGif}}) {
    for (std::size_t size = 0; size < bytes.size(); ++size) {
      EXPECT_NE(problem(bytes.substr(0, size), format), "")
          << extension_of(format) << " cut to " << size << " of " << bytes.size() << " bytes";
    }
  }
}

TEST(VideoContainer, WhatIsMissingIsNamed) {
  const Bytes ftyp = box("ftyp", "isom" + be32(512));
  EXPECT_EQ(problem(ftyp + box("mdat", "xyz"), VideoFormat::kMp4),
            "no moov box (the index, written last)");
  EXPECT_EQ(problem(ftyp + box("moov", ""), VideoFormat::kMp4), "no mdat box (the frames)");
  EXPECT_EQ(problem("", VideoFormat::kMp4), "empty file");
  const std::size_t size = mp4().size();
  EXPECT_EQ(problem(mp4() + "x", VideoFormat::kMp4), "truncated inside a box header at byte " +
                                                         std::to_string(size) + " (the file has " +
                                                         std::to_string(size + 1) + " bytes)");
  // A Segment whose size is still the "unknown" of a muxer that never came back to it.
  EXPECT_EQ(problem(webm(Bytes{char(0xFF), char(0xFF), char(0xFF), char(0xFF), char(0xFF),
                               char(0xFF), char(0xFF)}),
                    VideoFormat::kWebm),
            "the Segment's size was never written (the muxer did not finish)");
  EXPECT_EQ(problem("", VideoFormat::kWebm), "empty file");
  EXPECT_EQ(problem(gif(false), VideoFormat::kGif), "no image");
  EXPECT_EQ(problem(gif() + "zz", VideoFormat::kGif), "2 bytes follow its trailer");
  EXPECT_EQ(problem("GIF89b", VideoFormat::kGif), "it does not start with a GIF header");
}

// Real files from Debian's ffmpeg, four frames each, cut short at 40 places.
TEST(VideoContainer, RealVideosCutShortAreFound) {
  const auto ffmpeg = find_ffmpeg();
  if (!ffmpeg) GTEST_SKIP() << "ffmpeg is not installed";
  for (const VideoFormat format :
       {VideoFormat::kMp4, VideoFormat::kWebm, VideoFormat::kMov, VideoFormat::kGif}) {
    const fs::path target = scratch("clip." + extension_of(format));
    VideoSettings settings;
    settings.format = format;
    VideoStream stream;
    stream.width = 64;
    stream.height = 48;
    {
      VideoEncoder encoder(*ffmpeg, target, settings, stream);
      std::vector<std::uint8_t> frame(encoder.frame_bytes());
      for (int f = 0; f < 4; ++f) {
        for (std::size_t i = 0; i < frame.size(); ++i) frame[i] = std::uint8_t(i * 7 + f * 40);
        ASSERT_TRUE(encoder.write_frame(frame.data()));
      }
      ASSERT_TRUE(encoder.finish());
    }
    std::ifstream in(target, std::ios::binary);
    const Bytes whole{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_EQ(video_file_problem(target, format).value_or(""), "") << extension_of(format);
    for (int k = 0; k < 40; ++k) {
      const std::size_t size = whole.size() * k / 40;
      EXPECT_NE(problem(whole.substr(0, size), format), "")
          << extension_of(format) << " cut to " << size << " of " << whole.size() << " bytes";
    }
  }
}

}  // namespace
}  // namespace ndr
