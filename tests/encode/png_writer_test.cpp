// The project's PNG writer (encode/png_writer.h) against OpenImageIO: every frame it writes reads
// back through OIIO (libpng) bit-exact, 8 and 16 bits, with alpha and without, at odd sizes; it
// carries the same metadata and chunks as the OIIO writer it replaced (imageio/oiio_frame_writer.h,
// linked here), passes the project's PNG check, is written atomically, and fails cleanly.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/encode/png_structure.h>
#include <ndrender/encode/png_writer.h>
#include <ndrender/imageio/oiio_frame_writer.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_loader.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;

fs::path png_writer_scratch(const std::string& name) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "png_writer" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Random premultiplied colour: runs of one colour (as line art has), every alpha from 0 to 1
// (exact 0 and 1 included), and values outside [0, 1] and NaN that the quantiser must clamp.
Framebuffer noise(int w, int h, bool opaque, unsigned seed) {
  Framebuffer fb(w, h);
  fb.mark_dirty(0, 0, fb.width(), fb.height());  // written below, not drawn (framebuffer.h)
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  float run[4] = {0, 0, 0, 1};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (u(rng) < 0.3f) {
        const float pick = u(rng);
        const float a = opaque ? 1.0f : (pick < 0.1f ? 0.0f : pick < 0.2f ? 1.0f : u(rng));
        for (int c = 0; c < 3; ++c) run[c] = u(rng) * a;
        if (pick > 0.97f) run[0] = 1.5f;
        if (pick > 0.98f) run[1] = -0.25f;
        if (pick > 0.99f) run[2] = NAN;
        run[3] = a;
      }
      float* p = fb.pixel(x, y);
      for (int c = 0; c < 4; ++c) p[c] = run[c];
    }
  }
  return fb;
}

// The samples as the writer must store them: quantise_srgb*_row, which the writer's tests in
// image_output_test tie to the sRGB formula.
std::vector<std::uint16_t> expected_samples(const Framebuffer& fb, bool alpha, int bits) {
  const int ch = alpha ? 4 : 3;
  std::vector<std::uint16_t> out(std::size_t(fb.width()) * fb.height() * ch);
  std::vector<std::uint8_t> row8(std::size_t(fb.width()) * ch);
  for (int y = 0; y < fb.height(); ++y) {
    std::uint16_t* o = out.data() + std::size_t(y) * fb.width() * ch;
    if (bits == 16) {
      quantise_srgb16_row(fb.row(y), fb.width(), alpha, o);
    } else {
      quantise_srgb8_row(fb.row(y), fb.width(), alpha, row8.data());
      std::copy(row8.begin(), row8.end(), o);
    }
  }
  return out;
}

// The file's samples as libpng decodes them through OIIO: no conversion, alpha left straight.
struct Decoded {
  OIIO::ImageSpec spec;
  std::vector<std::uint16_t> samples;
};
Decoded decode(const fs::path& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  Decoded d;
  d.spec = in->spec();
  d.samples.resize(d.spec.image_pixels() * d.spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, d.spec.nchannels, OIIO::TypeDesc::UINT16, d.samples.data()))
      << in->geterror();
  if (d.spec.format == OIIO::TypeDesc::UINT8) {
    for (auto& s : d.samples) s = static_cast<std::uint16_t>(s / 257);  // exact: 8 → 16 is ×257
  }
  return d;
}

// The chunk types of a PNG, in order, with runs of IDAT folded into one.
std::vector<std::string> chunk_types(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  std::vector<std::string> types;
  for (std::size_t i = 8; i + 8 <= bytes.size();) {
    const auto b = [&](std::size_t k) { return std::uint32_t(std::uint8_t(bytes[i + k])); };
    const std::uint32_t n = (b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3);
    const std::string type(bytes.data() + i + 4, 4);
    if (types.empty() || type != "IDAT" || types.back() != "IDAT") types.push_back(type);
    i += 12 + n;
  }
  return types;
}

TEST(PngWriter, ReadsBackThroughOpenImageIoBitExact) {
  const fs::path dir = png_writer_scratch("roundtrip");
  const std::pair<int, int> sizes[] = {{1, 1}, {7, 5}, {333, 97}, {1, 64}, {130, 1}};
  unsigned seed = 1;
  for (const auto& [w, h] : sizes) {
    for (int bits : {8, 16}) {
      for (bool alpha : {false, true}) {
        const Framebuffer fb = noise(w, h, !alpha, seed++);
        const fs::path path = dir / ("f_" + std::to_string(w) + "x" + std::to_string(h) + "_" +
                                     std::to_string(bits) + (alpha ? "a" : "") + ".png");
        write_frame(fb, path, {ImageFormat::kPng, bits, alpha});
        SCOPED_TRACE(path.filename().string());
        EXPECT_EQ(png_structure_problem(path), std::nullopt);
        EXPECT_TRUE(frame_is_complete(path, {w, h}));
        const Decoded d = decode(path);
        ASSERT_EQ(d.spec.width, w);
        ASSERT_EQ(d.spec.height, h);
        ASSERT_EQ(d.spec.nchannels, alpha ? 4 : 3);
        EXPECT_EQ(d.spec.format, bits == 8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
        const std::vector<std::uint16_t> want = expected_samples(fb, alpha, bits);
        ASSERT_EQ(d.samples.size(), want.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < want.size(); ++i) differ += d.samples[i] != want[i];
        EXPECT_EQ(differ, 0u);  // bit-exact: no tolerance
      }
    }
  }
}

TEST(PngWriter, DrawnFramesReadOnlyTheirDirtySpansAndLoseNothing) {
  // A rendered frame's pixels outside its dirty set are the background (framebuffer.h), and the
  // writer quantises only the dirty spans: the file must still hold every pixel's samples, as
  // quantising the whole frame gives them. Frames drawn one after another into one framebuffer
  // (each restores what the one before drew), 8 and 16 bits, an opaque and a transparent scene.
  const fs::path dir = png_writer_scratch("dirty");
  for (const char* name : {"scenes/paper_fig1.json", "tests/golden/tesseract_trail/scene.json"}) {
    Scene scene = load_scene(fs::path(NDRENDER_SOURCE_DIR) / name);
    scene.image.width = 203;
    scene.image.height = 117;
    const FrameRenderer renderer(scene);
    FrameWorkspace workspace;
    Framebuffer fb;
    for (const int frame : {0, 3, 5}) {
      renderer.render(frame, workspace, fb, false, 1);
      ASSERT_LT(fb.dirty_pixels(), std::size_t(203 * 117)) << "the test needs clean pixels";
      for (const int bits : {8, 16}) {
        const bool alpha = scene.image.background_alpha < 1.0f;
        const fs::path path =
            dir / ("f" + std::to_string(frame) + "_" + std::to_string(bits) + ".png");
        write_frame(fb, path, {ImageFormat::kPng, bits, alpha});
        SCOPED_TRACE(std::string(name) + " " + path.filename().string());
        EXPECT_EQ(decode(path).samples, expected_samples(fb, alpha, bits));
      }
    }
  }
}

TEST(PngWriter, EveryEncoderAndFilterReadsBackBitExact) {
  // The line-art encoder (the default, encode/png_deflate.h) with each filter, with and without
  // its hashed matches, the small encoder (encode/png_small_encoder.h) and zlib with each filter,
  // which bench_png compares them with: the same samples back through OIIO from each, for noise
  // and for a drawn frame (runs, strokes repeated along rows), at odd sizes.
  const fs::path dir = png_writer_scratch("encoders");
  Scene scene = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/paper_fig1.json");
  scene.image.width = 257;
  scene.image.height = 131;
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  Framebuffer drawn;
  renderer.render(2, workspace, drawn, false, 1);
  const Framebuffer frames[] = {noise(301, 41, true, 77), std::move(drawn)};
  const PngCompression settings[] = {
      {PngEncoder::kLineArt, PngFilter::kAdaptive, 1, Z_DEFAULT_STRATEGY, true},
      {PngEncoder::kLineArt, PngFilter::kAdaptive, 1, Z_DEFAULT_STRATEGY, false},
      {PngEncoder::kLineArt, PngFilter::kNone, 1, Z_DEFAULT_STRATEGY, true},
      {PngEncoder::kLineArt, PngFilter::kNone, 1, Z_DEFAULT_STRATEGY, false},
      {PngEncoder::kLineArt, PngFilter::kSub, 1, Z_DEFAULT_STRATEGY, true},
      {PngEncoder::kLineArt, PngFilter::kUp, 1, Z_DEFAULT_STRATEGY, true},
      {PngEncoder::kLineArt, PngFilter::kPaeth, 1, Z_DEFAULT_STRATEGY, true},
      {PngEncoder::kZlib, PngFilter::kNone, 1, Z_DEFAULT_STRATEGY},
      {PngEncoder::kZlib, PngFilter::kSub, 1, Z_RLE},
      {PngEncoder::kZlib, PngFilter::kUp, 6, Z_DEFAULT_STRATEGY},
      {PngEncoder::kZlib, PngFilter::kPaeth, 6, Z_DEFAULT_STRATEGY},
      {PngEncoder::kZlib, PngFilter::kAdaptive, 6, Z_DEFAULT_STRATEGY},
      {PngEncoder::kSmall, PngFilter::kNone, 1, Z_DEFAULT_STRATEGY}};
  int i = 0;
  for (const Framebuffer& fb : frames) {
    const std::vector<std::uint16_t> want = expected_samples(fb, false, 8);
    for (const PngCompression& compression : settings) {
      const fs::path path = dir / ("encoder_" + std::to_string(i++) + ".png");
      {
        AtomicFile file(path);
        PngFormat format;
        format.width = fb.width();
        format.height = fb.height();
        format.compression = compression;
        PngWriter png(file, format);
        for (int y = 0; y < fb.height(); ++y) {
          quantise_srgb8_row(fb.row(y), fb.width(), false, png.row());
          png.write_row();
        }
        png.finish();
        file.commit();
      }
      SCOPED_TRACE(path.filename().string());
      EXPECT_EQ(png_structure_problem(path), std::nullopt);
      EXPECT_EQ(decode(path).samples, want);
    }
  }
}

TEST(PngWriter, DefaultEncoderFiltersAndSearchShrinkLineArt) {
  // The default's row filters and hashed matches must pay on line art: a drawn frame of
  // paper_fig1 at 640×480 is smaller with both than without either. Sizes only, no tolerance:
  // both are the same pixels (the tests above read every setting back).
  const fs::path dir = png_writer_scratch("shrink");
  Scene scene = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/paper_fig1.json");
  scene.image.width = 640;
  scene.image.height = 480;
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  Framebuffer fb;
  renderer.render(0, workspace, fb, false, 1);
  const auto size_with = [&](PngFilter filter, bool search) {
    const fs::path path = dir / "f.png";
    AtomicFile file(path);
    PngFormat format;
    format.width = fb.width();
    format.height = fb.height();
    format.compression.filter = filter;
    format.compression.search = search;
    PngWriter png(file, format);
    for (int y = 0; y < fb.height(); ++y) {
      quantise_srgb8_row(fb.row(y), fb.width(), false, png.row());
      png.write_row();
    }
    png.finish();
    file.commit();
    return fs::file_size(path);
  };
  const auto both = size_with(PngFilter::kAdaptive, true);
  EXPECT_LT(both, size_with(PngFilter::kAdaptive, false));
  EXPECT_LT(both, size_with(PngFilter::kNone, true));
  EXPECT_LT(both, size_with(PngFilter::kNone, false));
}

TEST(PngWriter, SamePixelsMetadataAndChunksAsTheOpenImageIoWriter) {
  const fs::path dir = png_writer_scratch("same");
  for (int bits : {8, 16}) {
    for (bool alpha : {false, true}) {
      for (double dpi : {0.0, 300.0}) {
        const Framebuffer fb = noise(61, 39, !alpha, 7u + bits + alpha);
        const FrameFileOptions options{ImageFormat::kPng, bits, alpha, dpi};
        const std::string stem = std::to_string(bits) + (alpha ? "a" : "") + (dpi > 0 ? "d" : "");
        const fs::path ours = dir / (stem + "_ours.png"), theirs = dir / (stem + "_oiio.png");
        const fs::path small = dir / (stem + "_small.png");
        write_frame(fb, ours, options);
        oiio_write_frame(fb, theirs, options);
        FrameFileOptions small_options = options;
        small_options.png_compression = PngCompressionMode::kSmall;
        write_frame(fb, small, small_options);
        SCOPED_TRACE(stem);
        const Decoded a = decode(ours), b = decode(theirs);
        EXPECT_EQ(a.samples, b.samples);
        EXPECT_EQ(decode(small).samples, b.samples);
        EXPECT_EQ(chunk_types(ours), chunk_types(theirs));
        EXPECT_EQ(chunk_types(small), chunk_types(theirs));
        // Every attribute OIIO reports for the old file, with the same value, and no other.
        ASSERT_EQ(a.spec.extra_attribs.size(), b.spec.extra_attribs.size());
        for (const OIIO::ParamValue& p : b.spec.extra_attribs) {
          const OIIO::ParamValue* q = a.spec.find_attribute(p.name());
          ASSERT_NE(q, nullptr) << p.name();
          EXPECT_EQ(q->get_string(), p.get_string()) << p.name();
        }
        if (dpi > 0) {
          EXPECT_NEAR(a.spec.get_float_attribute("XResolution"), 300.0f, 0.01f);
        }
      }
    }
  }
}

TEST(PngWriter, LargeFramesSpanSeveralIdatChunks) {
  // Noise does not compress: more than PngWriter::kIdatBytes of data, so several IDAT chunks.
  const fs::path path = png_writer_scratch("large") / "frame.png";
  Framebuffer fb(700, 300);
  fb.mark_dirty(0, 0, fb.width(), fb.height());  // written below, not drawn (framebuffer.h)
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 700 * 4; ++x) fb.row(y)[x] = x % 4 == 3 ? 1.0f : u(rng);
  for (PngCompressionMode mode : {PngCompressionMode::kFast, PngCompressionMode::kSmall}) {
    write_frame(fb, path, {ImageFormat::kPng, 8, false, 0, mode});
    EXPECT_GT(fs::file_size(path), PngWriter::kIdatBytes);
    EXPECT_EQ(png_structure_problem(path), std::nullopt);
    EXPECT_EQ(decode(path).samples, expected_samples(fb, false, 8));
  }
}

TEST(PngWriter, AFailedWriteLeavesNoFile) {
  // A folder that does not exist: OutputError naming the target, nothing written.
  const fs::path missing = png_writer_scratch("fail") / "no" / "frame.png";
  const Framebuffer fb = noise(5, 5, true, 9);
  EXPECT_THROW(write_frame(fb, missing, {}), OutputError);
  EXPECT_FALSE(fs::exists(missing.parent_path()));
  // An exception between rows: the temporary is removed and the target untouched.
  const fs::path dir = png_writer_scratch("abandon");
  try {
    AtomicFile file(dir / "x.png");
    PngFormat format;
    format.width = format.height = 3;
    PngWriter png(file, format);
    png.write_row();
    throw std::runtime_error("stop");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace ndr
