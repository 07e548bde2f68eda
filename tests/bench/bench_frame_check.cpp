// What `render --resume` and `frames --check` pay per finished frame: the full check of a
// 1920×1080 8-bit PNG frame of paper_fig1 (output/frame_files.h: for a PNG, the project's own
// pass over every chunk, CRC and inflated row, encode/png_structure.h), against OpenImageIO
// decoding every scanline of the same file (what the check did before it had its own pass), in the
// same run.
//
//   build/tests/bench/bench_frame_check
#include <OpenImageIO/imageio.h>
#include <benchmark/benchmark.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/render/render_animation.h>
#include <ndrender/scene/scene_loader.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Frame 30 of paper_fig1 at 1920×1080, rendered once into a temporary folder.
const fs::path& frame_file() {
  static const fs::path path = [] {
    const fs::path dir =
        fs::temp_directory_path() / ("ndr_bench_frame_check_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    ndr::Scene scene = ndr::load_scene(NDRENDER_SOURCE_DIR "/scenes/paper_fig1.json");
    scene.image.width = 1920;
    scene.image.height = 1080;
    ndr::RenderOptions options;
    options.output_dir = dir;
    options.frames = {30};
    ndr::render_animation(scene, options);
    return ndr::frame_file(scene, options, 30);
  }();
  return path;
}

void bm_check_frame(benchmark::State& state) {
  const fs::path& p = frame_file();
  for (auto _ : state) benchmark::DoNotOptimize(ndr::frame_is_complete(p, {1920, 1080}));
  state.counters["bytes"] = static_cast<double>(fs::file_size(p));
}

void bm_oiio_decode(benchmark::State& state) {
  const fs::path& p = frame_file();
  for (auto _ : state) {
    auto in = OIIO::ImageInput::open(p.string());
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<unsigned char> rows(spec.scanline_bytes(true) * 64);
    for (int y = 0; y < spec.height; y += 64) {
      const int end = std::min(y + 64, spec.height);
      benchmark::DoNotOptimize(in->read_scanlines(0, 0, y, end, 0, 0, spec.nchannels,
                                                  OIIO::TypeDesc::UNKNOWN, rows.data()));
    }
  }
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && !run.error_occurred) {
        seconds_[run.benchmark_name()] =
            run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_summary() const {
    const auto check = seconds_.find("check_frame"), oiio = seconds_.find("oiio_decode");
    if (check == seconds_.end() || oiio == seconds_.end()) return;
    std::printf(
        "\nfull check of a 1920x1080 PNG: %.2f ms of CPU; OpenImageIO decode %.2f ms: "
        "%.2fx\n",
        check->second * 1e3, oiio->second * 1e3, oiio->second / check->second);
  }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  frame_file();  // render before any timing
  benchmark::RegisterBenchmark("check_frame", bm_check_frame)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("oiio_decode", bm_oiio_decode)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_summary();
  benchmark::Shutdown();
  fs::remove_all(frame_file().parent_path());
  return 0;
}
