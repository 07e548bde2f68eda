// The PNG check (encode/png_structure.h) on PNG files built here byte by byte: sound files pass
// and OpenImageIO decodes them (so the check's idea of a sound file is libpng's), and each kind of
// damage is found with its own one-line reason, without libpng.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <ndrender/encode/png_structure.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;

void put32(Bytes& b, std::uint32_t v) {
  const std::size_t at = b.size();
  b.resize(at + 4);
  for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<unsigned char>(v >> (24 - 8 * i));
}

Bytes chunk(const std::string& type, const Bytes& data, bool good_crc = true) {
  Bytes c;
  put32(c, static_cast<std::uint32_t>(data.size()));
  for (char letter : type) c.push_back(static_cast<unsigned char>(letter));
  c.resize(8 + data.size());
  std::copy(data.begin(), data.end(), c.begin() + 8);
  std::uint32_t crc = static_cast<std::uint32_t>(crc32(0, c.data() + 4, c.size() - 4));
  if (!good_crc) crc ^= 1;
  put32(c, crc);
  return c;
}

Bytes ihdr(std::uint32_t w, std::uint32_t h, int bits, int colour, int interlace = 0) {
  Bytes d;
  put32(d, w);
  put32(d, h);
  d.insert(d.end(), {static_cast<unsigned char>(bits), static_cast<unsigned char>(colour), 0, 0,
                     static_cast<unsigned char>(interlace)});
  return chunk("IHDR", d);
}

Bytes deflate(const Bytes& raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  Bytes out(size);
  EXPECT_EQ(compress(out.data(), &size, raw.data(), static_cast<uLong>(raw.size())), Z_OK);
  out.resize(size);
  return out;
}

// Rows of a grey 8-bit image: `rows` rows of `width` pixels, each with filter byte `filter`.
Bytes grey_rows(int width, int rows, unsigned char filter = 0) {
  Bytes raw;
  for (int y = 0; y < rows; ++y) {
    raw.push_back(filter);
    for (int x = 0; x < width; ++x) raw.push_back(static_cast<unsigned char>(40 * x + 7 * y));
  }
  return raw;
}

Bytes png(const std::vector<Bytes>& chunks) {
  Bytes file{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  for (const Bytes& c : chunks) file.insert(file.end(), c.begin(), c.end());
  return file;
}

class PngStructureTest : public testing::Test {
 protected:
  void SetUp() override {
    path_ =
        fs::path(testing::TempDir()) / ("ndr_png_structure_" + std::to_string(::getpid()) + ".png");
  }
  void TearDown() override { fs::remove(path_); }

  std::optional<std::string> check(const Bytes& file) {
    std::ofstream(path_, std::ios::binary)
        .write(reinterpret_cast<const char*>(file.data()),
               static_cast<std::streamsize>(file.size()));
    return png_structure_problem(path_);
  }

  // OpenImageIO (libpng) decodes every scanline of the file last checked.
  bool oiio_decodes() {
    auto in = OIIO::ImageInput::open(path_.string());
    if (!in) return false;
    std::vector<float> pixels(static_cast<std::size_t>(in->spec().image_pixels()) *
                              static_cast<std::size_t>(in->spec().nchannels));
    return in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  }

  fs::path path_;
};

TEST_F(PngStructureTest, SoundPlainImagePassesAndDecodes) {
  const auto problem =
      check(png({ihdr(5, 3, 8, 0), chunk("IDAT", deflate(grey_rows(5, 3))), chunk("IEND", {})}));
  EXPECT_FALSE(problem) << *problem;
  EXPECT_TRUE(oiio_decodes());
}

TEST_F(PngStructureTest, ImageDataSplitOverManyChunksPasses) {
  const Bytes data = deflate(grey_rows(40, 30));
  std::vector<Bytes> chunks{ihdr(40, 30, 8, 0)};
  for (unsigned char byte : data) chunks.push_back(chunk("IDAT", {byte}));  // one byte per chunk
  chunks.push_back(chunk("IEND", {}));
  const auto problem = check(png(chunks));
  EXPECT_FALSE(problem) << *problem;
  EXPECT_TRUE(oiio_decodes());
}

TEST_F(PngStructureTest, InterlacedImagesPassAndDecode) {
  // Adam7 (PNG spec §8.2), counted by hand: an 8×8 grey image has passes of 1×1, 1×1, 2×1, 2×2,
  // 4×2, 4×4 and 8×4 pixels, 79 bytes with one filter byte per row; a 5×3 image has 1×1, 1×1,
  // (none), 1×1, 3×1, 2×2 and 5×1, 22 bytes.
  for (const auto& [w, h, bytes] : {std::tuple{8, 8, 79}, std::tuple{5, 3, 22}}) {
    Bytes raw(static_cast<std::size_t>(bytes), 0);  // filter 0 everywhere, black pixels
    const auto problem =
        check(png({ihdr(w, h, 8, 0, 1), chunk("IDAT", deflate(raw)), chunk("IEND", {})}));
    EXPECT_FALSE(problem) << w << "×" << h << ": " << *problem;
    EXPECT_TRUE(oiio_decodes()) << w << "×" << h;
    raw.pop_back();
    EXPECT_TRUE(check(png({ihdr(w, h, 8, 0, 1), chunk("IDAT", deflate(raw)), chunk("IEND", {})})))
        << "one byte short of " << w << "×" << h;
  }
}

TEST_F(PngStructureTest, DamageIsFoundWithItsReason) {
  const Bytes good = deflate(grey_rows(5, 3));
  Bytes bad_filter = grey_rows(5, 3);
  bad_filter[6] = 5;  // row 1's filter byte
  const Bytes not_zlib{1, 2, 3, 4, 5, 6, 7, 8};
  Bytes trailing = good;
  trailing.push_back(0);
  const struct {
    std::vector<Bytes> chunks;
    std::string reason;
  } cases[] = {
      {{ihdr(5, 3, 8, 0), chunk("IDAT", deflate(bad_filter)), chunk("IEND", {})},
       "the image data is corrupt: row 1 has filter type 5 (expected 0 to 4)"},
      {{ihdr(5, 3, 8, 0), chunk("IDAT", deflate(grey_rows(5, 2))), chunk("IEND", {})},
       "the image data ends before the last row its IHDR declares"},
      {{ihdr(5, 3, 8, 0), chunk("IDAT", deflate(grey_rows(5, 4))), chunk("IEND", {})},
       "the image data is longer than its IHDR declares"},
      {{ihdr(5, 3, 8, 0), chunk("IDAT", not_zlib), chunk("IEND", {})},
       "the image data is corrupt (zlib: incorrect header check)"},
      {{ihdr(5, 3, 8, 0), chunk("IDAT", trailing), chunk("IEND", {})},
       "the image data goes on after its zlib stream ends"},
      {{ihdr(5, 3, 8, 0), chunk("tEXt", {'a', 0, 'b'}, false), chunk("IDAT", good),
        chunk("IEND", {})},
       "the tEXt chunk at byte 33 fails its CRC"},
      {{ihdr(5, 3, 8, 0), chunk("IDAT", good), chunk("IEND", {}, false)},
       "the IEND chunk at byte " + std::to_string(33 + 12 + good.size()) + " fails its CRC"},
      {{ihdr(5, 3, 8, 3), chunk("IDAT", good), chunk("IEND", {})}, "a palette image without PLTE"},
      {{ihdr(5, 3, 4, 2), chunk("IDAT", good), chunk("IEND", {})},
       "its IHDR has colour type 2 with bit depth 4, which PNG does not allow"},
      {{ihdr(1000001, 3, 8, 0), chunk("IDAT", good), chunk("IEND", {})},
       "its IHDR says 1000001×3 pixels; expected sides from 1 to 1000000"},
      {{chunk("IDAT", good), chunk("IEND", {})}, "it does not start with IHDR"},
      {{ihdr(5, 3, 8, 0), chunk("IEND", {})}, "it has no IDAT chunk"},
      {{ihdr(5, 3, 8, 0), chunk("IDAT", Bytes(good.begin(), good.begin() + 5)),
        chunk("tEXt", {'a', 0, 'b'}), chunk("IDAT", Bytes(good.begin() + 5, good.end())),
        chunk("IEND", {})},
       "its IDAT chunks are not one run (another IDAT at byte " + std::to_string(33 + 12 + 5 + 15) +
           ")"},
      {{ihdr(5, 3, 8, 0), chunk("QQQQ", {}), chunk("IDAT", good), chunk("IEND", {})},
       "an unknown critical chunk QQQQ at byte 33"},
  };
  for (const auto& c : cases) {
    const auto problem = check(png(c.chunks));
    ASSERT_TRUE(problem) << c.reason;
    EXPECT_EQ(*problem, c.reason);
  }
}

TEST_F(PngStructureTest, HugeDeclaredImageCostsOnlyWhatTheFileHolds) {
  // 1 000 000 × 1 000 000 RGBA16 pixels declared (8 TB of rows), a few bytes of data: the check
  // streams through what is there and stops, allocating only its fixed buffers.
  const auto problem = check(png(
      {ihdr(1000000, 1000000, 16, 6), chunk("IDAT", deflate(Bytes(1000, 0))), chunk("IEND", {})}));
  ASSERT_TRUE(problem);
  EXPECT_EQ(*problem, "the image data ends before the last row its IHDR declares");
}

TEST_F(PngStructureTest, FuzzSeedsPassAndDecode) {
  // The seed corpus of tests/fuzz/png_fuzzer.cpp: frames as ndrender writes them (8- and 16-bit
  // RGBA) and hand-made files of other kinds (interlaced grey, a 2-bit palette with tRNS, 16-bit
  // grey + alpha with filters 1 and 4). Each passes and decodes, so the fuzzer starts from sound
  // files.
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(NDRENDER_SOURCE_DIR "/tests/fuzz/corpus/png")) {
    std::ifstream in(entry.path(), std::ios::binary);
    const Bytes file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto problem = check(file);
    EXPECT_FALSE(problem) << entry.path() << ": " << *problem;
    EXPECT_TRUE(oiio_decodes()) << entry.path();
    ++seeds;
  }
  EXPECT_GE(seeds, 5);
}

TEST_F(PngStructureTest, NotAPngIsLeftToTheImageReader) {
  EXPECT_FALSE(check({'G', 'I', 'F', '8', '9', 'a'}));
  EXPECT_FALSE(check({}));
}

}  // namespace
}  // namespace ndr
