// Point-cloud benchmarks: 10⁴, 10⁵ and 10⁶ points in 8-D (four Gaussian clusters, a class column,
// seeded), 2.5 px dots coloured by class, 1920×1080, orthographic, the scene of
// tests/bench/points_vs_matplotlib.sh (which times whole processes against matplotlib). Here,
// in one run, CPU time of the thread:
//   ReadCsv/N           load_scene of the scene, reading the points' CSV (N rows, 9 columns);
//   Frame/N/reference   one frame through the reference path (FastPaths::kNone: the draw list
//                       sorted by std::sort, every dot a generic stroke, OrderedCompositor);
//   Frame/N/dots        the same frame through the dot splats (raster/dot_splats.h);
//   Frame/N/dots_2threads  the same on two threads (wall time);
//   DrawList/N/…        the draw list alone (projection; the reference's also sorts);
// each frame from the pose to the finished float framebuffer (no PNG), after one frame untimed
// (the buffers' growth, once per process). The frame advances every iteration (five frames of
// the turn). At the end: the speed-up of the dot path, and how far its pictures are from the
// reference's (the largest difference of a channel over every frame of the turn, against the
// bound of raster/splat_layer.h: ε = kSkipTransmittance plus rounding, 2⁻¹⁴).
//
//   build/tests/bench/bench_points
//   build/tests/bench/bench_points --benchmark_filter=1000000
#include <benchmark/benchmark.h>
#include <ndrender/raster/splat_layer.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_loader.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

namespace ndr {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 5;
const int kCounts[] = {10000, 100000, 1000000};

fs::path bench_dir() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("ndrender_bench_points_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The points' CSV and the scene reading it, written once per count.
fs::path scene_file(int count) {
  const fs::path json = bench_dir() / ("points" + std::to_string(count) + ".json");
  if (fs::exists(json)) return json;
  std::mt19937_64 rng(8);
  std::normal_distribution<double> centre(0.0, 1.5), noise(0.0, 0.4);
  double centres[4][8];
  for (auto& c : centres)
    for (double& x : c) x = centre(rng);
  std::ofstream csv(bench_dir() / ("p" + std::to_string(count) + ".csv"));
  csv << "x0,x1,x2,x3,x4,x5,x6,x7,class\n";
  char line[256];
  for (int i = 0; i < count; ++i) {
    const auto k = static_cast<int>(rng() % 4);
    int n = 0;
    for (int d = 0; d < 8; ++d)
      n += std::snprintf(line + n, sizeof line - n, "%.6g,", centres[k][d] + noise(rng));
    std::snprintf(line + n, sizeof line - n, "c%d\n", k);
    csv << line;
  }
  std::ofstream(json) << R"({"dim": 8, "animation": {"frames": )" << kFrames
                      << R"(}, "image": {"width": 1920, "height": 1080, "background": "#101014"},
 "camera": {"projection": "orthographic"},
 "objects": [{"shape": {"type": "points", "file": "p)"
                      << count << R"(.csv", "color_by": "class"}, "style": {"vertex_radius": 2.5},
   "keys": [{"frame": 0}, {"frame": 4, "rotations": [[0, 7, 45.8], [1, 6, 28.6]]}]}]})";
  return json;
}

const Scene& scene_of(int count) {
  static std::map<int, Scene> scenes;
  auto it = scenes.find(count);
  if (it == scenes.end()) it = scenes.emplace(count, load_scene(scene_file(count), 1)).first;
  return it->second;
}

void BM_ReadCsv(benchmark::State& state, int count) {
  const fs::path json = scene_file(count);
  for (auto _ : state) benchmark::DoNotOptimize(load_scene(json, 1));
}

void BM_Frame(benchmark::State& state, FrameRenderer::FastPaths paths, int threads, int count) {
  const FrameRenderer renderer(scene_of(count), {}, paths);
  FrameWorkspace workspace;
  Framebuffer framebuffer;
  // A first frame outside the timing: the buffers grow to their size once per process.
  renderer.render(kFrames - 1, workspace, framebuffer, false, threads);
  int frame = 0;
  for (auto _ : state) {
    renderer.render(frame, workspace, framebuffer, false, threads);
    frame = (frame + 1) % kFrames;
  }
}

// The draw list alone (the projection; the reference's includes its sort).
void BM_DrawList(benchmark::State& state, FrameRenderer::FastPaths paths, int count) {
  const FrameRenderer renderer(scene_of(count), {}, paths);
  FrameWorkspace workspace;
  int frame = 0;
  for (auto _ : state) {
    renderer.project(frame, workspace, FrameRenderer::DrawOrder::kAny, 1);
    frame = (frame + 1) % kFrames;
  }
}

// The largest difference of a channel between the dot path's frames and the reference's (−1 if
// the frame did not take the dot path).
float picture_difference(int count) {
  const FrameRenderer fast(scene_of(count)),
      reference(scene_of(count), {}, FrameRenderer::FastPaths::kNone);
  FrameWorkspace wf, wr;
  Framebuffer ff, fr;
  float worst = 0;
  for (int f = 0; f < kFrames; ++f) {
    fast.render(f, wf, ff, false, 2);
    reference.render(f, wr, fr, false, 1);
    if (!wf.list.dots_unsorted) return -1;  // not the dot path at all
    const std::size_t n = std::size_t{4} * ff.width() * ff.height();
    for (std::size_t i = 0; i < n; ++i)
      worst = std::max(worst, std::abs(ff.data()[i] - fr.data()[i]));
  }
  return worst;
}

void register_all() {
  for (const int n : kCounts) {
    benchmark::RegisterBenchmark(("ReadCsv/" + std::to_string(n)).c_str(), BM_ReadCsv, n)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(n >= 1000000 ? 2 : 5);
    benchmark::RegisterBenchmark(("Frame/" + std::to_string(n) + "/reference").c_str(), BM_Frame,
                                 FrameRenderer::FastPaths::kNone, 1, n)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
    for (const auto paths : {FrameRenderer::FastPaths::kNone, FrameRenderer::FastPaths::kAll}) {
      const char* which = paths == FrameRenderer::FastPaths::kNone ? "/reference" : "/dots";
      benchmark::RegisterBenchmark(("DrawList/" + std::to_string(n) + which).c_str(), BM_DrawList,
                                   paths, n)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.5);
    }
    benchmark::RegisterBenchmark(("Frame/" + std::to_string(n) + "/dots").c_str(), BM_Frame,
                                 FrameRenderer::FastPaths::kAll, 1, n)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
    benchmark::RegisterBenchmark(("Frame/" + std::to_string(n) + "/dots_2threads").c_str(),
                                 BM_Frame, FrameRenderer::FastPaths::kAll, 2, n)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(1.0);
  }
}

// Collects each frame case's time a frame (CPU, or real for the two-thread case).
class Summary : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const std::string& name = r.run_name.function_name;
      const double t = (name.find("2threads") != std::string::npos ? r.real_accumulated_time
                                                                   : r.cpu_accumulated_time) /
                       double(r.iterations) * 1e3;
      times[name] = t;
    }
  }
  std::map<std::string, double> times;
};

}  // namespace
}  // namespace ndr

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  ndr::register_all();
  ndr::Summary summary;
  benchmark::RunSpecifiedBenchmarks(&summary);
  std::printf(
      "\n| points | reference, CPU ms a frame | dots, CPU ms | speed-up | dots on 2 threads, "
      "wall ms | pictures: largest difference of a channel |\n|---|---|---|---|---|---|\n");
  for (const int n : ndr::kCounts) {
    const std::string p = "Frame/" + std::to_string(n) + "/";
    const auto ref = summary.times.find(p + "reference"), dots = summary.times.find(p + "dots"),
               two = summary.times.find(p + "dots_2threads");
    if (ref == summary.times.end() || dots == summary.times.end()) continue;
    const float worst = ndr::picture_difference(n);
    const float bound = ndr::kSkipTransmittance + 1.0f / 16384;
    std::printf("| %d | %.1f | %.1f | %.2fx | %.1f | %s: %.2g (bound %.2g) |\n", n, ref->second,
                dots->second, ref->second / dots->second,
                two == summary.times.end() ? 0.0 : two->second,
                worst >= 0 && worst <= bound ? "within the bound" : "OUT OF BOUND", worst, bound);
  }
  std::printf(
      "(target: a 10^6-point frame <= 60 ms on both cores, PNG included: "
      "tests/bench/points_vs_matplotlib.sh)\n");
  std::error_code ec;
  std::filesystem::remove_all(ndr::bench_dir(), ec);
  benchmark::Shutdown();
  return 0;
}
