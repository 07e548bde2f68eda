// SampleSet: CSV and image-folder input of the Gaussian experiment, and their errors.
#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/experiment/sample_set.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace ndr {
namespace {

namespace fs = std::filesystem;

class SampleSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ndr_sample_set_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path csv(const std::string& text) {
    const fs::path p = dir_ / "s.csv";
    std::ofstream(p) << text;
    return p;
  }
  std::string error_of(const fs::path& p) {
    try {
      read_sample_set(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  void write_grey(const fs::path& p, int w, int h, float base, int channels = 1) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const float v = base + 0.01f * (x + w * y);
        std::vector<float> px(channels, v);
        buf.setpixel(x, y, px.data(), channels);
      }
    }
    ASSERT_TRUE(buf.write(p.string(), OIIO::TypeDesc::UINT16)) << buf.geterror();
  }

  fs::path dir_;
};

TEST_F(SampleSetTest, CsvSkipsCommentsAndBlankLines) {
  const SampleSet s = read_sample_set(csv("# header comment\n1, 2,3\n\n  4,5e-1 ,-6\r\n"));
  ASSERT_EQ(s.samples.rows(), 2);
  ASSERT_EQ(s.samples.cols(), 3);
  EXPECT_EQ(s.samples(1, 1), 0.5);
  EXPECT_EQ(s.samples(1, 2), -6);
  EXPECT_EQ(s.image_width, 0);
}

TEST_F(SampleSetTest, CsvErrorsSayWhere) {
  const std::string f = (dir_ / "s.csv").string();
  EXPECT_EQ(error_of(csv("1,2\n3,x\n")),
            f + ":2:3: 'x' is not a number; expected comma-separated numbers");
  EXPECT_EQ(error_of(csv("1,2\n3,4,5\n")), f + ":2: has 3 values; expected 2 like line 1");
  EXPECT_EQ(error_of(csv("1,,2\n")),
            f + ":1:3: '' is not a number; expected comma-separated numbers");
  EXPECT_EQ(error_of(csv("1,nan\n")), f + ":1:3: 'nan' is not a finite number");
  EXPECT_EQ(error_of(csv("# nothing\n")),
            f + ": has no samples; expected one sample a line, comma-separated");
  EXPECT_EQ(error_of(dir_ / "none"),
            (dir_ / "none").string() +
                ": no such file or folder; expected a folder of images or a CSV file");
}

TEST_F(SampleSetTest, ImageFolderIsReadInNameOrderAsGreyscale) {
  write_grey(dir_ / "b.png", 4, 3, 0.5f);
  write_grey(dir_ / "a.png", 4, 3, 0.25f, 3);  // colour: luma of equal channels is the grey value
  std::ofstream(dir_ / "notes.txt") << "ignored";
  const SampleSet s = read_sample_set(dir_);
  ASSERT_EQ(s.samples.rows(), 2);
  ASSERT_EQ(s.samples.cols(), 12);
  EXPECT_EQ(s.image_width, 4);
  EXPECT_EQ(s.image_height, 3);
  // 16-bit PNG quantisation: 1/65535 ≈ 1.5e-5; the luma weights sum to 1 within 1e-7.
  EXPECT_NEAR(s.samples(0, 0), 0.25, 2e-5);
  EXPECT_NEAR(s.samples(1, 0), 0.5, 2e-5);
  EXPECT_NEAR(s.samples(1, 5), 0.55, 2e-5);  // row-major: pixel (1, 1) of a 4-wide image
}

TEST_F(SampleSetTest, ImageFolderErrors) {
  EXPECT_EQ(error_of(dir_),
            dir_.string() + ": has no image files; expected greyscale images (.png, .pgm, ...)");
  write_grey(dir_ / "a.png", 4, 3, 0.5f);
  write_grey(dir_ / "b.png", 5, 3, 0.5f);
  EXPECT_EQ(error_of(dir_), (dir_ / "b.png").string() +
                                ": is 5x3; expected 4x3 like a.png (scale the images to one size)");
  fs::remove(dir_ / "b.png");
  std::ofstream(dir_ / "c.png") << "not a png";
  EXPECT_NE(error_of(dir_).find((dir_ / "c.png").string() + ": cannot read the image"),
            std::string::npos);
}

// Every input is a regular file within its limit, checked before it is read.
TEST_F(SampleSetTest, CsvMustBeARegularFile) {
  const fs::path fifo = dir_ / "fifo.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(fifo), fifo.string() + ": the CSV file '" + fifo.string() +
                                "' is a FIFO, not a regular file; expected a file");
}

TEST_F(SampleSetTest, CsvValuesAreFiniteNumbersAtTheirColumn) {
  const std::string f = (dir_ / "s.csv").string();
  EXPECT_EQ(error_of(csv("1,inf\n")), f + ":1:3: 'inf' is not a finite number");
  EXPECT_EQ(error_of(csv("1,-1e999\n")), f + ":1:3: '-1e999' is not a finite number");
  // Columns count code points; echoed fields are escaped.
  EXPECT_EQ(error_of(csv("1,2\n\xc3\xa9,\x1b[2J\n")),
            f + ":2:1: '\xc3\xa9' is not a number; expected comma-separated numbers");
  EXPECT_EQ(error_of(csv("\xc3\xa9\xc3\xa9 ,\x1b[2J\n")),
            f + ":1:1: '\xc3\xa9\xc3\xa9' is not a number; expected comma-separated numbers");
  EXPECT_EQ(error_of(csv("1,2\n3, \x1b[2J\n")),
            f + ":2:4: '\\x1b[2J' is not a number; expected comma-separated numbers");
  EXPECT_EQ(read_sample_set(csv("+1,2\n")).samples(0, 0), 1.0);
}

TEST_F(SampleSetTest, ImageFilesMustBeRegularFilesWithinTheLimit) {
  write_grey(dir_ / "a.png", 4, 3, 0.5f);
  const fs::path fifo = dir_ / "b.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(dir_), fifo.string() + ": is not a regular file; expected an image file");
  fs::remove(fifo);
  fs::create_directory(dir_ / "c.png");
  EXPECT_EQ(error_of(dir_), (dir_ / "c.png").string() + ": is a folder; expected an image file");
  fs::remove(dir_ / "c.png");
  const fs::path big = dir_ / "d.png";
  std::ofstream(big) << "x";
  fs::resize_file(big, kMaxImageFileBytes + 1);  // sparse: takes no space
  EXPECT_EQ(error_of(dir_), big.string() +
                                ": is 268 435 457 bytes; expected at most 268 435 456 (256 MiB), "
                                "the limit for an image file");
  // (Not opened at the limit: OpenImageIO then tries every format's reader on 256 MiB.)
}

// A header is enough to refuse an image: no pixel is read or allocated for it.
TEST_F(SampleSetTest, ImageSizesAreBoundedFromTheHeader) {
  std::ofstream(dir_ / "huge.pgm") << "P5\n30000 30000\n255\n" << std::string(16, '\0');
  EXPECT_EQ(error_of(dir_), (dir_ / "huge.pgm").string() +
                                ": is 30000x30000 with 1 channels: 900 000 000 values; expected at "
                                "most 134 217 728 values (1.0 GiB of doubles) (scale the image "
                                "down)");
  fs::remove(dir_ / "huge.pgm");
  // 15 images of 3000x3000 are 135 000 000 values, one image 9 000 000.
  for (int i = 0; i < 15; ++i)
    std::ofstream(dir_ / ("i" + std::to_string(10 + i) + ".pgm")) << "P5\n3000 3000\n255\n";
  EXPECT_EQ(error_of(dir_), (dir_ / "i10.pgm").string() +
                                ": is 3000x3000: the 15 images of the folder hold 135 000 000 "
                                "values; expected at most 134 217 728 values (1.0 GiB of doubles) "
                                "(scale the images down, or use fewer)");
}

}  // namespace
}  // namespace ndr
