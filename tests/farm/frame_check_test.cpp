#include "farm/frame_check.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;

class FrameCheckTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("ndr_frame_check_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_png(const std::string& name, int w, int h) {
    const fs::path p = dir_ / name;
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w * h * 3), 0);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 37);
    auto out = OIIO::ImageOutput::create(p.string());
    EXPECT_TRUE(out && out->open(p.string(), OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8)) &&
                out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) && out->close());
    return p;
  }

  fs::path dir_;
};

TEST_F(FrameCheckTest, CompleteFrameHasNoProblem) {
  EXPECT_EQ(frame_problem(write_png("frame_0000.png", 32, 24), 32, 24), std::nullopt);
}

TEST_F(FrameCheckTest, MissingFrame) {
  EXPECT_EQ(frame_problem(dir_ / "frame_0001.png", 32, 24), "missing");
}

TEST_F(FrameCheckTest, WrongSize) {
  const std::optional<std::string> p = frame_problem(write_png("frame_0002.png", 16, 24), 32, 24);
  ASSERT_TRUE(p);
  EXPECT_NE(p->find("16×24"), std::string::npos) << *p;
}

TEST_F(FrameCheckTest, TruncatedFrame) {
  // The header survives, the pixel data does not: only decoding every row finds it.
  const fs::path whole = write_png("whole.png", 64, 64);
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path cut = dir_ / "frame_0003.png";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::optional<std::string> p = frame_problem(cut, 64, 64);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->find('\n'), std::string::npos) << *p;
}

TEST_F(FrameCheckTest, NotAnImage) {
  const fs::path p = dir_ / "frame_0004.png";
  std::ofstream(p) << "not a png";
  EXPECT_TRUE(frame_problem(p, 32, 24));
}

}  // namespace
}  // namespace ndr
