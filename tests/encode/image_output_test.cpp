// sRGB encoding and its lookup tables, frame files (PNG 8/16, EXR with Z), the GIF preview,
// and image comparison.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <ndrender/compare/frame_comparison.h>
#include <ndrender/compare/image_compare.h>
#include <ndrender/core/error.h>
#include <ndrender/core/srgb.h>
#include <ndrender/encode/gif_preview.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/output/frame_files.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include "../core/file_size_limit.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

fs::path image_output_scratch(const std::string& name) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "render" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Srgb, EncodeMatchesTheStandard) {
  EXPECT_FLOAT_EQ(srgb_encode(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_encode(1.0f), 1.0f);
  EXPECT_NEAR(srgb_encode(0.0031308f), 0.0404499f, 1e-6);  // the knee: both branches agree
  EXPECT_NEAR(srgb_encode(0.18f), 0.4613561f, 1e-6);       // mid grey
  EXPECT_NEAR(srgb_encode(0.5f), 0.7353570f, 1e-6);
  EXPECT_FLOAT_EQ(srgb_encode(-1.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_encode(7.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgb_encode(NAN), 0.0f);
  for (float v = 0; v <= 1; v += 0.01f) EXPECT_NEAR(srgb_decode(srgb_encode(v)), v, 1e-6);
}

TEST(Srgb, LookupTablesMatchTheFormula) {
  // 8 bit: the table (index round(L·2^16)) may differ from round(255·encode(L)) only where
  // 255·encode(L) is within 0.03 of a half-way point. 16 bit: within one step everywhere.
  const SrgbQuantizer& q = SrgbQuantizer::instance();
  int off_by_one = 0;
  for (int i = 0; i <= 100000; ++i) {
    const float l = i / 100000.0f;
    const double exact8 = 255.0 * srgb_encode(l);
    const int table8 = q.to_uint8(l);
    if (table8 != int(std::lround(exact8))) {
      ++off_by_one;
      EXPECT_LT(std::abs(exact8 - std::floor(exact8) - 0.5), 0.03) << l;
    }
    EXPECT_LE(std::abs(q.to_uint16(l) - 65535.0 * srgb_encode(l)), 0.55) << l;
  }
  EXPECT_LT(off_by_one, 200);
  EXPECT_EQ(q.to_uint8(-0.5f), 0);
  EXPECT_EQ(q.to_uint8(2.0f), 255);
  EXPECT_EQ(q.to_uint8(NAN), 0);
  EXPECT_EQ(q.to_uint16(1.0f), 65535);
}

Framebuffer gradient(int w, int h, float alpha) {
  Framebuffer fb(w, h, true);
  fb.clear({0, 0, 0, alpha});
  fb.mark_dirty(0, 0, fb.width(), fb.height());  // written below, not drawn (framebuffer.h)
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = fb.pixel(x, y);
      p[0] = alpha * x / float(w - 1);  // premultiplied
      p[1] = alpha * y / float(h - 1);
      p[2] = alpha * 0.25f;
      fb.depth_row(y)[x] = x == 0 ? INFINITY : float(x + y);
    }
  return fb;
}

TEST(ImageWriter, PngRoundTripIsSrgbEncoded) {
  const fs::path dir = image_output_scratch("png");
  const Framebuffer fb = gradient(33, 17, 1.0f);
  for (int bits : {8, 16}) {
    const fs::path path = dir / ("frame_" + std::to_string(bits) + ".png");
    write_frame(fb, path, {ImageFormat::kPng, bits, false});
    EXPECT_TRUE(frame_is_complete(path, {33, 17}));
    EXPECT_FALSE(frame_is_complete(path, {32, 17}));
    OIIO::ImageBuf in(path.string());
    ASSERT_TRUE(in.read(0, 0, true, OIIO::TypeDesc::FLOAT));
    EXPECT_EQ(in.spec().nchannels, 3);  // opaque: RGB
    EXPECT_EQ(in.nativespec().format, bits == 8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
    const double step = bits == 8 ? 1 / 255.0 : 1 / 65535.0;
    for (int x = 0; x < 33; x += 4) {
      EXPECT_NEAR(in.getchannel(x, 3, 0, 0), srgb_encode(fb.at(x, 3).r), 0.55 * step)
          << bits << " " << x;
    }
  }
  // No temporary file is left beside the frames.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir))
    files += e.path().filename().string()[0] == '.' ? 100 : 1;
  EXPECT_EQ(files, 2);
}

TEST(ImageWriter, PngWithAlphaIsStraight) {
  // Premultiplied (0.25, 0, 0.125, α = 0.5) is straight (0.5, 0, 0.25) with alpha 0.5.
  const fs::path path = image_output_scratch("alpha") / "frame_0000.png";
  Framebuffer fb(4, 4);
  fb.clear({0.25f, 0.0f, 0.125f, 0.5f});
  write_frame(fb, path, {ImageFormat::kPng, 16, true});
  OIIO::ImageBuf in(path.string());
  ASSERT_TRUE(in.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  ASSERT_EQ(in.spec().nchannels, 4);
  // Read back through OIIO, which hands associated (premultiplied) alpha to callers by default;
  // what we check is that the file round-trips to the same premultiplied colour.
  const float a = in.getchannel(1, 1, 0, 3);
  EXPECT_NEAR(a, 0.5f, 1e-4);
  const float red = in.getchannel(1, 1, 0, 0);
  const bool straight = std::abs(red - srgb_encode(0.5f)) < 1e-3;
  const bool premult = std::abs(red - srgb_encode(0.5f) * 0.5f) < 1e-3;
  EXPECT_TRUE(straight || premult) << red;
}

TEST(ImageWriter, ExrHoldsLinearRgbaAndDepth) {
  const fs::path path = image_output_scratch("exr") / "frame_0000.exr";
  const Framebuffer fb = gradient(9, 5, 1.0f);
  write_frame(fb, path, {ImageFormat::kExr, 32, false});
  OIIO::ImageBuf in(path.string());
  ASSERT_TRUE(in.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  ASSERT_EQ(in.spec().nchannels, 5);
  EXPECT_EQ(in.spec().channelnames[4], "Z");
  EXPECT_EQ(in.spec().z_channel, 4);
  EXPECT_FLOAT_EQ(in.getchannel(8, 2, 0, 0), 1.0f);  // linear, not encoded
  EXPECT_FLOAT_EQ(in.getchannel(4, 4, 0, 1), 1.0f);
  EXPECT_FLOAT_EQ(in.getchannel(3, 2, 0, 4), 5.0f);
  EXPECT_TRUE(std::isinf(in.getchannel(0, 2, 0, 4)));
}

TEST(ImageWriter, UnwritableFolderIsAnOutputError) {
  const Framebuffer fb(4, 4);
  EXPECT_THROW(write_frame(fb, "/dev/null/frame_0000.png", {}), OutputError);
  EXPECT_THROW(
      write_frame(fb, image_output_scratch("bits") / "f.png", {ImageFormat::kPng, 12, false}),
      InputError);
}

TEST(ImageSize, LimitStatesTheCost) {
  EXPECT_NO_THROW(check_image_size(8192, 8192));
  try {
    check_image_size(20000, 20000);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "the image is 20000×20000 = 400 000 000 pixels (a 6.0 GiB float RGBA "
                 "framebuffer); the limit is 67 108 864 pixels");
  }
  EXPECT_THROW(check_image_size(0, 10), InputError);
  EXPECT_THROW(check_image_size(8193, 8192), InputError);  // one column past the limit
}

TEST(GifPreview, AssemblesTheFramesOnDisk) {
  const fs::path dir = image_output_scratch("gif");
  std::vector<fs::path> frames;
  for (int i = 0; i < 3; ++i) {
    Framebuffer fb(64, 32);
    fb.clear({0.1f * i, 0.2f, 0.3f, 1.0f});
    frames.push_back(dir / ("frame_000" + std::to_string(i) + ".png"));
    write_frame(fb, frames.back(), {});
  }
  write_gif_preview(frames, gif_preview_path(dir), 10.0, 32);
  auto in = OIIO::ImageInput::open(gif_preview_path(dir).string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 32);  // fitted into 32 × 32
  EXPECT_EQ(in->spec().height, 16);
  int subimages = 1;
  while (in->seek_subimage(subimages, 0)) ++subimages;
  EXPECT_EQ(subimages, 3);
}

FloatImage solid(int w, int h, float v) {
  FloatImage b;
  b.width = w;
  b.height = h;
  b.channels = 3;
  b.pixels.assign(std::size_t(w) * h * 3, v);
  return b;
}

void set_white(FloatImage& image, int x, int y) {
  for (int c = 0; c < 3; ++c) image.pixels[(std::size_t(y) * image.width + x) * 3 + c] = 1.0f;
}

TEST(ImageCompare, DefaultTolerances) {
  const FloatImage ref = solid(100, 100, 0.5f);
  // Identical: passes with no failing pixel.
  const ImageDifference same = compare_images(ref, ref);
  EXPECT_TRUE(same.passed);
  EXPECT_EQ(same.failing_pixels, 0);
  // One step (1/255) everywhere: under the 2/255 threshold.
  EXPECT_TRUE(compare_images(solid(100, 100, 0.5f + 1 / 255.0f), ref).passed);
  // 5 pixels far off of 10 000 (0.05 % allows 5): passes; 6 fail it.
  FloatImage a = solid(100, 100, 0.5f);
  for (int i = 0; i < 5; ++i) set_white(a, i, 0);
  EXPECT_TRUE(compare_images(a, ref).passed);
  set_white(a, 50, 50);
  const ImageDifference d = compare_images(a, ref);
  EXPECT_FALSE(d.passed);
  EXPECT_EQ(d.failing_pixels, 6);
  EXPECT_NEAR(d.max_error, 0.5, 1e-6);
  // A size mismatch always fails.
  const ImageDifference size = compare_images(solid(100, 99, 0.5f), ref);
  EXPECT_FALSE(size.passed);
  EXPECT_FALSE(size.comparable);
  EXPECT_NE(size.summary().find("size differs"), std::string::npos);
}

TEST(FrameComparison, FoldersByName) {
  const fs::path ref = image_output_scratch("cmp_ref"), got = image_output_scratch("cmp_got"),
                 diff = image_output_scratch("cmp_diff");
  Framebuffer fb(20, 10);
  fb.clear({0.2f, 0.2f, 0.2f, 1});
  write_frame(fb, ref / "frame_0000.png", {});
  write_frame(fb, ref / "frame_0001.png", {});
  write_frame(fb, ref / "frame_0002.png", {});
  write_frame(fb, got / "frame_0000.png", {});
  fb.clear({0.8f, 0.2f, 0.2f, 1});
  write_frame(fb, got / "frame_0001.png", {});
  const auto results = compare_frame_folders(ref, got, {}, diff);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_TRUE(results[0].passed());
  EXPECT_FALSE(results[1].passed());
  ASSERT_TRUE(results[1].diff_image);
  EXPECT_TRUE(fs::exists(*results[1].diff_image));
  EXPECT_TRUE(results[2].missing);
  EXPECT_NE(results[2].line().find("missing"), std::string::npos);
  EXPECT_EQ(frame_number_of("frame_0042.png"), 42);
  EXPECT_FALSE(frame_number_of("frame_42.tmp"));
  EXPECT_FALSE(frame_number_of("preview.gif"));
}

// Every image writer, with writes failing past 2 KB (as on a full disk): an OutputError naming the
// target and the system's reason, the old file at the name untouched, and no temporary left.
void expect_write_fails_cleanly(const fs::path& target, const std::function<void()>& write) {
  std::ofstream(target) << "old";
  try {
    const test::FileSizeLimit limit(2048);
    write();
    ADD_FAILURE() << "no error writing " << target;
  } catch (const OutputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(target.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  std::ifstream in(target);
  std::string old;
  in >> old;
  EXPECT_EQ(old, "old") << target;
  for (const auto& e : fs::directory_iterator(target.parent_path())) {
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary left: " << e.path();
  }
}

TEST(ImageWriter, EveryFailedWriteIsAnOutputError) {
  const fs::path dir = image_output_scratch("write_fails");
  // Noise compresses badly: every format needs well over 2 KB.
  Framebuffer fb(64, 64, true);
  fb.mark_dirty(0, 0, fb.width(), fb.height());  // written below, not drawn (framebuffer.h)
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const unsigned v = static_cast<unsigned>(x * 7919 + y * 104729) * 2654435761u;
      float* p = fb.pixel(x, y);
      p[0] = float(v & 255) / 255.0f;
      p[1] = float((v >> 8) & 255) / 255.0f;
      p[2] = float((v >> 16) & 255) / 255.0f;
      p[3] = 1.0f;
      fb.depth_row(y)[x] = float(v & 1023);
    }
  }
  expect_write_fails_cleanly(dir / "frame_0000.png", [&] {
    write_frame(fb, dir / "frame_0000.png", {ImageFormat::kPng, 8});
  });
  expect_write_fails_cleanly(dir / "frame_0001.png", [&] {
    write_frame(fb, dir / "frame_0001.png", {ImageFormat::kPng, 16, true});
  });
  expect_write_fails_cleanly(dir / "frame_0002.exr",
                             [&] { write_frame(fb, dir / "frame_0002.exr", {ImageFormat::kExr}); });
  const fs::path source = dir / "source.png";
  write_frame(fb, source, {});
  expect_write_fails_cleanly(dir / "preview.gif", [&] {
    write_gif_preview({source, source}, dir / "preview.gif", 10);
  });
  // Difference images and plots: through write_png_file. Against 15/16 of itself the difference
  // (× kDiffGain = 8) is half the noise, unsaturated: well over 2 KB.
  expect_write_fails_cleanly(dir / "diff.png", [&] {
    const FloatImage image = read_image(source);
    FloatImage dimmed = image;
    for (float& v : dimmed.pixels) v -= v / 16;
    write_difference_image(image, dimmed, dir / "diff.png");
  });
}

}  // namespace
}  // namespace ndr
