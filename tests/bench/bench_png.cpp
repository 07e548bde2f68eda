// The PNG frame path (encode/png_writer.h with its line-art encoder encode/png_deflate.h,
// encode/image_writer.h) against the one it replaced, OpenImageIO's PNG writer at zlib level 1
// with no row filter fed by one look-up per sample, in the same run: time per frame and file
// size, for frame 30 of paper_fig1 (a 4-cube, line art on a flat background) at 800×800 and
// 1920×1080 and a frame of the 12-cube (dense line art) at 1920×1920, 8 and 16 bits. Also the
// other compressions (the project's writer through zlib level 1 with no filter, as it was before
// the line-art encoder, with the Sub or Up filter, Z_RLE, libdeflate level 1 on the whole image),
// and the row quantiser alone (it reuses the samples of a pixel equal to the one before)
// against one table look-up per sample.
//
// Then file sizes against Pillow's default method (what `Image.save("x.png")` does for an RGB
// picture: each row's filter chosen by the least sum of absolute values, zlib level 6; here
// through the project's writer with PngFilter::kAdaptive, the same chunks as our frames), on four
// frames of what users render: paper_fig1 (frame 0, 960×720), cell120_cells (frame 10 at
// 1920×1080, coloured translucent cells), the 12-cube at 1920×1920 and points_6d_clusters (frame
// 10, points coloured by class); for the default encoder and `--png-compression small`, with each
// one's time, and the geometric mean of the size ratios; beside them the default encoder without
// its row filters and hashed matches (as it was before them), with either alone, with Paeth on
// every row, and libdeflate at levels 1, 4 and 6 on the adaptively filtered picture.
//
//   build/tests/bench/bench_png
#include <benchmark/benchmark.h>
#include <libdeflate.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/srgb.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/encode/png_row_filter.h>
#include <ndrender/encode/png_writer.h>
#include <ndrender/imageio/atomic_image_output.h>
#include <ndrender/imageio/oiio_frame_writer.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_loader.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace ndr;

const fs::path& bench_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("ndr_bench_png_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// Frame 30 of paper_fig1 at width × height (sparse line art: a 4-cube's 32 edges), except at
// 1920×1920: frame 9 of the 12-cube of throughput_vs_cairo.sh (tests/bench/cube12_1920.json,
// 24 576 translucent edges: dense line art, few runs, most pixels touched).
const Framebuffer& frame(int width, int height) {
  static std::map<std::pair<int, int>, Framebuffer> frames;
  auto it = frames.find({width, height});
  if (it != frames.end()) return it->second;
  const bool cube12 = width == 1920 && height == 1920;
  Scene scene = load_scene(cube12 ? NDRENDER_SOURCE_DIR "/tests/bench/cube12_1920.json"
                                  : NDRENDER_SOURCE_DIR "/scenes/paper_fig1.json");
  scene.image.width = width;
  scene.image.height = height;
  const FrameRenderer renderer(scene);
  FrameWorkspace ws;
  Framebuffer fb;
  renderer.render(cube12 ? 9 : 30, ws, fb, false, 1);
  return frames.emplace(std::pair{width, height}, std::move(fb)).first->second;
}

// The frames of the size table: {scene, frame, width, height (0: the scene's)}.
struct SizeFrame {
  const char* name;
  const char* scene;
  int frame, width, height;
};
constexpr SizeFrame kSizeFrames[] = {
    {"paper_fig1", NDRENDER_SOURCE_DIR "/scenes/paper_fig1.json", 0, 0, 0},
    {"cell120_cells", NDRENDER_SOURCE_DIR "/scenes/cell120_cells.json", 10, 1920, 1080},
    {"cube12_1920", NDRENDER_SOURCE_DIR "/tests/bench/cube12_1920.json", 9, 0, 0},
    {"points_6d_clusters", NDRENDER_SOURCE_DIR "/scenes/points_6d_clusters.json", 10, 0, 0}};

// The encoders of the size table: the two the CLI offers first (their geometric means are
// printed), then the line-art encoder as it was before its row filters and hashed matches, with
// each of the two alone, with Paeth on every row, libdeflate at levels 1, 4 and 6 on the
// adaptively filtered picture (whole in memory), and Pillow's method.
constexpr const char* kSizeEncoders[] = {
    "default", "small",       "unfiltered_nosearch", "unfiltered",  "nosearch",
    "paeth",   "libdeflate1", "libdeflate4",         "libdeflate6", "pillow"};
PngCompression size_encoder(const std::string& name) {
  if (name == "small") return PngCompression{PngEncoder::kSmall};
  if (name == "pillow") {
    return PngCompression{PngEncoder::kZlib, PngFilter::kAdaptive, 6, Z_DEFAULT_STRATEGY};
  }
  PngCompression c;
  if (name.find("unfiltered") != std::string::npos) c.filter = PngFilter::kNone;
  if (name.find("nosearch") != std::string::npos) c.search = false;
  if (name == "paeth") c.filter = PngFilter::kPaeth;
  return c;
}

const Framebuffer& size_frame(const SizeFrame& f) {
  static std::map<std::string, Framebuffer> frames;
  auto it = frames.find(f.name);
  if (it != frames.end()) return it->second;
  Scene scene = load_scene(f.scene);
  if (f.width > 0) scene.image.width = f.width, scene.image.height = f.height;
  const FrameRenderer renderer(scene);
  FrameWorkspace ws;
  Framebuffer fb;
  renderer.render(f.frame, ws, fb, false, 1);
  return frames.emplace(f.name, std::move(fb)).first->second;
}

fs::path target(const std::string& name) { return bench_dir() / (name + ".png"); }

void set_bytes(benchmark::State& state, const fs::path& path) {
  state.counters["bytes"] = static_cast<double>(fs::file_size(path));
}

// Today's path before this writer: OpenImageIO's PNG writer (level 1, no filter) fed by one
// quantiser look-up per sample, as encode/image_writer.cpp did.
void bm_oiio(benchmark::State& state, int w, int h, int bits, const std::string& name) {
  const Framebuffer& fb = frame(w, h);
  const SrgbQuantizer& q = SrgbQuantizer::instance();
  for (auto _ : state) {
    AtomicImageOutput file(target(name));
    OIIO::ImageSpec spec(w, h, 3, bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", 1);
    spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
    spec.attribute("oiio:ColorSpace", "sRGB");
    file.open(spec);
    std::vector<std::uint8_t> row8(std::size_t(w) * 3);
    std::vector<std::uint16_t> row16(std::size_t(w) * 3);
    for (int y = 0; y < h; ++y) {
      const float* px = fb.row(y);
      bool ok;
      if (bits == 16) {
        for (int x = 0; x < 3 * w; ++x) row16[x] = q.to_uint16(px[x / 3 * 4 + x % 3]);
        ok = file.output().write_scanline(y, 0, OIIO::TypeDesc::UINT16, row16.data());
      } else {
        for (int x = 0; x < 3 * w; ++x) row8[x] = q.to_uint8(px[x / 3 * 4 + x % 3]);
        ok = file.output().write_scanline(y, 0, OIIO::TypeDesc::UINT8, row8.data());
      }
      if (!ok) file.fail("write failed");
    }
    file.commit();
  }
  set_bytes(state, target(name));
}

// OpenImageIO's PNG writer as the image I/O module still has it (imageio/oiio_frame_writer.h),
// fed by the new row quantiser: the encoders alone compared.
void bm_oiio_module(benchmark::State& state, int w, int h, int bits, const std::string& name) {
  const Framebuffer& fb = frame(w, h);
  FrameFileOptions options;
  options.bits = bits;
  for (auto _ : state) oiio_write_frame(fb, target(name), options);
  set_bytes(state, target(name));
}

void bm_own(benchmark::State& state, int w, int h, int bits, const std::string& name) {
  const Framebuffer& fb = frame(w, h);
  FrameFileOptions options;
  options.bits = bits;
  for (auto _ : state) write_frame(fb, target(name), options);
  set_bytes(state, target(name));
}

// `fb` as an 8-bit RGB PNG through the project's writer with `compression`.
void write_with(const Framebuffer& fb, const PngCompression& compression, const fs::path& path) {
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

// The project's writer with other compression settings (8 bit RGB); `zlib1_nofilter` is what it
// wrote before the line-art encoder (encode/png_deflate.h).
void bm_variant(benchmark::State& state, int w, int h, PngCompression compression,
                const std::string& name) {
  const Framebuffer& fb = frame(w, h);
  for (auto _ : state) write_with(fb, compression, target(name));
  set_bytes(state, target(name));
}

// One frame of the size table through the project's writer with `compression`.
void bm_sized(benchmark::State& state, const SizeFrame* f, PngCompression compression,
              const std::string& name) {
  const Framebuffer& fb = size_frame(*f);
  for (auto _ : state) write_with(fb, compression, target(name));
  set_bytes(state, target(name));
}

void put32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  put32(out, static_cast<std::uint32_t>(
                 crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

// A minimal 8-bit RGB PNG (IHDR, one IDAT, IEND) of the zlib stream `data`.
void write_minimal_png(const fs::path& path, int w, int h, const std::uint8_t* data,
                       std::size_t n) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put32(ihdr, std::uint32_t(w));
  put32(ihdr, std::uint32_t(h));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", std::string(reinterpret_cast<const char*>(data), n));
  chunk(png, "IEND", "");
  write_file_atomically(path, png);
}

// One frame of the size table, adaptively filtered (encode/png_row_filter.h) into memory and
// compressed whole by libdeflate at `level`.
void bm_sized_libdeflate(benchmark::State& state, const SizeFrame* f, int level,
                         const std::string& name) {
  const Framebuffer& fb = size_frame(*f);
  const int w = fb.width(), h = fb.height();
  const std::size_t row = std::size_t(w) * 3;
  libdeflate_compressor* c = libdeflate_alloc_compressor(level);
  std::vector<std::uint8_t> raw((row + 1) * std::size_t(h)), q(row), above(row);
  std::vector<std::uint8_t> packed(libdeflate_zlib_compress_bound(c, raw.size()));
  for (auto _ : state) {
    for (int y = 0; y < h; ++y) {
      quantise_srgb8_row(fb.row(y), w, false, q.data());
      filter_row_adaptive(q.data(), y > 0 ? above.data() : nullptr, row, 3,
                          raw.data() + (row + 1) * std::size_t(y));
      q.swap(above);
    }
    const std::size_t n =
        libdeflate_zlib_compress(c, raw.data(), raw.size(), packed.data(), packed.size());
    write_minimal_png(target(name), w, h, packed.data(), n);
  }
  libdeflate_free_compressor(c);
  set_bytes(state, target(name));
}

// libdeflate (whole-buffer only: the image is quantised and filtered into memory first) at level
// 1, with the Sub filter or none; a minimal PNG (IHDR, one IDAT, IEND).
void bm_libdeflate(benchmark::State& state, int w, int h, bool sub, const std::string& name) {
  const Framebuffer& fb = frame(w, h);
  libdeflate_compressor* c = libdeflate_alloc_compressor(1);
  const std::size_t row = std::size_t(w) * 3 + 1;
  std::vector<std::uint8_t> raw(row * h), q(std::size_t(w) * 3);
  std::vector<std::uint8_t> packed(libdeflate_zlib_compress_bound(c, raw.size()));
  for (auto _ : state) {
    for (int y = 0; y < h; ++y) {
      std::uint8_t* r = raw.data() + row * y;
      quantise_srgb8_row(fb.row(y), w, false, q.data());
      r[0] = sub ? 1 : 0;
      for (std::size_t i = 0; i < q.size(); ++i)
        r[1 + i] = sub && i >= 3 ? static_cast<std::uint8_t>(q[i] - q[i - 3]) : q[i];
    }
    const std::size_t n =
        libdeflate_zlib_compress(c, raw.data(), raw.size(), packed.data(), packed.size());
    write_minimal_png(target(name), w, h, packed.data(), n);
  }
  libdeflate_free_compressor(c);
  set_bytes(state, target(name));
}

// Quantising the frame to 8-bit sRGB: the writer's row quantiser against one to_uint8() call
// per sample, as the writer did before.
void bm_quantise_rows(benchmark::State& state, int w, int h) {
  const Framebuffer& fb = frame(w, h);
  std::vector<std::uint8_t> out(std::size_t(w) * 3);
  for (auto _ : state) {
    for (int y = 0; y < h; ++y) quantise_srgb8_row(fb.row(y), w, false, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}

void bm_quantise_samples(benchmark::State& state, int w, int h) {
  const Framebuffer& fb = frame(w, h);
  const SrgbQuantizer& q = SrgbQuantizer::instance();
  std::vector<std::uint8_t> out(std::size_t(w) * 3);
  for (auto _ : state) {
    for (int y = 0; y < h; ++y) {
      const float* px = fb.row(y);
      for (int x = 0; x < w; ++x) {
        out[3 * x] = q.to_uint8(px[4 * x]);
        out[3 * x + 1] = q.to_uint8(px[4 * x + 1]);
        out[3 * x + 2] = q.to_uint8(px[4 * x + 2]);
      }
    }
    benchmark::DoNotOptimize(out.data());
  }
}

struct Result {
  double seconds = 0, bytes = 0;
};

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && !run.error_occurred) {
        Result& r = results_[run.benchmark_name()];
        r.seconds = run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
        const auto b = run.counters.find("bytes");
        if (b != run.counters.end()) r.bytes = b->second;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_summary() const {
    std::printf("\n%-34s %10s %10s %12s\n", "PNG write (against OpenImageIO)", "CPU ms", "speed-up",
                "bytes");
    for (const char* size : {"800x800", "1920x1080", "1920x1920"}) {
      for (const char* bits : {"8", "16"}) {
        const std::string base = std::string("oiio/") + size + "/" + bits;
        const auto b = results_.find(base);
        if (b == results_.end()) continue;
        for (const auto& [name, r] : results_) {
          if (name.find(std::string("/") + size + "/" + bits) == std::string::npos) continue;
          std::printf("%-34s %10.3f %9.2fx %12.0f\n", name.c_str(), r.seconds * 1e3,
                      b->second.seconds / r.seconds, r.bytes);
        }
      }
    }
    const auto rows = results_.find("quantise_rows/1920x1080");
    const auto samples = results_.find("quantise_samples/1920x1080");
    if (rows != results_.end() && samples != results_.end()) {
      std::printf("\nquantise 1920x1080 to 8 bit: rows %.3f ms, per sample %.3f ms: %.2fx\n",
                  rows->second.seconds * 1e3, samples->second.seconds * 1e3,
                  samples->second.seconds / rows->second.seconds);
    }
    print_sizes();
  }

  // The size table: each encoder's bytes as a ratio to Pillow's method, and its time.
  void print_sizes() const {
    std::printf("\n%-20s %-8s %10s %12s %9s\n", "frame (against Pillow)", "encoder", "CPU ms",
                "bytes", "size");
    double log_sum[2] = {0, 0};
    int count = 0;
    for (const SizeFrame& f : kSizeFrames) {
      const auto pillow = results_.find(std::string("sizes/") + f.name + "/pillow");
      if (pillow == results_.end()) continue;
      ++count;
      int k = 0;
      for (const char* encoder : kSizeEncoders) {
        const auto r = results_.find(std::string("sizes/") + f.name + "/" + encoder);
        if (r == results_.end()) continue;
        const double ratio = r->second.bytes / pillow->second.bytes;
        if (k < 2) log_sum[k] += std::log(ratio);
        ++k;
        std::printf("%-20s %-8s %10.1f %12.0f %8.3fx\n", f.name, encoder, r->second.seconds * 1e3,
                    r->second.bytes, ratio);
      }
    }
    if (count > 0) {
      std::printf(
          "geometric mean of the size ratios: default %.3fx, small %.3fx (targets: "
          "default <= 1.10x on each frame; small <= 1.00x on each, <= 0.90x mean)\n",
          std::exp(log_sum[0] / count), std::exp(log_sum[1] / count));
    }
  }

 private:
  std::map<std::string, Result> results_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::pair<int, int> sizes[] = {{800, 800}, {1920, 1080}, {1920, 1920}};
  for (const auto& [w, h] : sizes) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    frame(w, h);  // render before any timing
    for (int bits : {8, 16}) {
      const std::string tail = "/" + size + "/" + std::to_string(bits);
      const std::string s = size + "_" + std::to_string(bits);
      benchmark::RegisterBenchmark(("oiio" + tail).c_str(), bm_oiio, w, h, bits, "oiio_" + s)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("own" + tail).c_str(), bm_own, w, h, bits, "own_" + s)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("oiio_module" + tail).c_str(), bm_oiio_module, w, h, bits,
                                   "oiio_module_" + s)
          ->Unit(benchmark::kMillisecond);
    }
    const std::string tail = "/" + size + "/8";
    benchmark::RegisterBenchmark(("rle_sub" + tail).c_str(), bm_variant, w, h,
                                 PngCompression{PngEncoder::kZlib, PngFilter::kSub, 1, Z_RLE},
                                 "rle_sub_" + size)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
        ("zlib1_sub" + tail).c_str(), bm_variant, w, h,
        PngCompression{PngEncoder::kZlib, PngFilter::kSub, 1, Z_DEFAULT_STRATEGY},
        "zlib1_sub_" + size)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
        ("zlib1_nofilter" + tail).c_str(), bm_variant, w, h,
        PngCompression{PngEncoder::kZlib, PngFilter::kNone, 1, Z_DEFAULT_STRATEGY},
        "zlib1_none_" + size)
        ->Unit(benchmark::kMillisecond);
    for (int level : {6, 9}) {
      for (PngFilter f : {PngFilter::kNone, PngFilter::kSub, PngFilter::kUp}) {
        const std::string n = "zlib" + std::to_string(level) + "_f" + std::to_string(int(f));
        benchmark::RegisterBenchmark(
            (n + tail).c_str(), bm_variant, w, h,
            PngCompression{PngEncoder::kZlib, f, level, Z_DEFAULT_STRATEGY}, n + "_" + size)
            ->Unit(benchmark::kMillisecond);
      }
    }
    benchmark::RegisterBenchmark(("rle_nofilter" + tail).c_str(), bm_variant, w, h,
                                 PngCompression{PngEncoder::kZlib, PngFilter::kNone, 1, Z_RLE},
                                 "rle_none_" + size)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("rle_up" + tail).c_str(), bm_variant, w, h,
                                 PngCompression{PngEncoder::kZlib, PngFilter::kUp, 1, Z_RLE},
                                 "rle_up_" + size)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
        ("zlib1_up" + tail).c_str(), bm_variant, w, h,
        PngCompression{PngEncoder::kZlib, PngFilter::kUp, 1, Z_DEFAULT_STRATEGY},
        "zlib1_up_" + size)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("libdeflate1_nofilter" + tail).c_str(), bm_libdeflate, w, h,
                                 false, "libdeflate_none_" + size)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("libdeflate1_sub" + tail).c_str(), bm_libdeflate, w, h, true,
                                 "libdeflate_sub_" + size)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("quantise_rows/" + size).c_str(), bm_quantise_rows, w, h)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("quantise_samples/" + size).c_str(), bm_quantise_samples, w, h)
        ->Unit(benchmark::kMillisecond);
  }
  for (const SizeFrame& f : kSizeFrames) {
    size_frame(f);  // render before any timing
    for (const char* encoder : kSizeEncoders) {
      const std::string name = std::string("sizes/") + f.name + "/" + encoder;
      if (std::string(encoder).rfind("libdeflate", 0) == 0) {
        benchmark::RegisterBenchmark(name.c_str(), bm_sized_libdeflate, &f, encoder[10] - '0',
                                     std::string("sized_") + f.name + "_" + encoder)
            ->Unit(benchmark::kMillisecond);
        continue;
      }
      benchmark::RegisterBenchmark(name.c_str(), bm_sized, &f, size_encoder(encoder),
                                   std::string("sized_") + f.name + "_" + encoder)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_summary();
  benchmark::Shutdown();
  fs::remove_all(bench_dir());
  return 0;
}
