// Render benchmarks: frames per second of the rasteriser and of rasteriser + PNG,
// for the default scene (scenes/paper_fig1.json) and n-cubes (n = 4, 8, 12, 16) fitted to
// 1920×1080, each beside cairo (Debian's libcairo) drawing the same projected strokes, one
// cairo_stroke() per segment, in the same run. The ratios and the targets are printed at the end:
//   - 12-cube, raster alone: ndrender ≥ 5× faster than cairo, and the later target ≥ 10×;
//   - default scene and 4-cube, raster alone: ≥ 1.5×;
//   - default scene with PNG output: ndrender ≥ 2× faster than cairo drawing + saving;
// and, in child processes (peak RSS from wait4), one 1920×1080 frame of the 16-cube and of
// scenes/hypercube_20d.json (the 20-cube: 10.5 M edges) rendered through render_animation to PNG:
//   - 20-cube: < 2 GiB, and the later target ≤ 1 GiB.
// The views of the 120-cell at 1920×1080 (views.h here), each frame timed beside its baseline,
// the plain projection of the same object, interleaved in one benchmark (CPU time of the thread;
// counters ms, base_ms and the ratio x_base):
//   - a slice sweeping through it, edges, dots and translucent faces: ≤ 5 ms a frame (cut plus
//     draw; the counter cut_ms is the draw list alone);
//   - its stereographic projection (edges as arcs): ≤ 3× its perspective projection;
//   - its faces lit (face_shading flat, smooth): ≤ 1.3× the same faces unlit.
//
//   build/tests/bench/bench_render                      everything (the 20-cube takes a while)
//   build/tests/bench/bench_render --skip-memory        without the memory children
//   build/tests/bench/bench_render --benchmark_filter=Cube12
//   build/tests/bench/bench_render --skip-memory --benchmark_filter=Views
//
// Fairness: both sides draw on one core. ndrender's time includes projecting the frame (pose,
// view, chain, framing) and its depth sort; cairo is handed the finished pixel segments and only
// strokes them. The n-cubes are drawn in one flat colour (no depth cue), so both sides draw the
// same segments in the same colours; the default scene keeps its depth cue, which ndrender
// interpolates along each edge and cairo gets as one colour per segment. cairo blends in 8-bit
// sRGB; ndrender in float linear light.
#include <benchmark/benchmark.h>
#include <cairo.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/raster/depth_cue.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/render/render_animation.h>
#include <ndrender/scene/scene_loader.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "cairo_strokes.h"
#include "generic_rotation.h"
#include "views.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

// A generic pose of the n-cube: rotations in planes (k, k+3 mod n) by varied angles, so that no
// two vertices project to one point (as scenes/hypercube_20d.json does).
Scene hypercube_scene(int n) {
  Scene scene;
  scene.name = "bench_hypercube_" + std::to_string(n);
  scene.dim = n;
  scene.image.width = 1920;
  scene.image.height = 1080;
  scene.camera.steps.assign(n - 2, ProjectionStep{1.3, 3.0});
  SceneObject cube;
  cube.name = "cube";
  cube.mesh = make_hypercube(n);
  cube.motion = PosePath({{0.0, {bench::generic_rotation(n), Eigen::VectorXd::Zero(n)}}});
  cube.style.edge_width_px = 1.0f;
  cube.style.vertex_radius_px = 0.0f;  // segments only: the comparison is about stroking edges
  cube.style.opacity = n >= 12 ? 0.35f : 1.0f;
  cube.style.edge_color = {0.8f, 0.85f, 1.0f};
  // One flat colour per segment, as cairo is given: both sides do the same work. (The default
  // scene keeps its depth cue, which ndrender interpolates along each edge and cairo does not.)
  cube.style.depth_cue = DepthCue::kNone;
  scene.objects.push_back(std::move(cube));
  return scene;
}

struct Case {
  std::string name;
  Scene scene;
  int frame = 0;
};

std::vector<Case>& cases() {
  static std::vector<Case> all = [] {
    std::vector<Case> c;
    Scene fig1 = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/paper_fig1.json");
    fig1.image.width = 1920;
    fig1.image.height = 1080;
    const int middle = fig1.animation.frame_count / 2;
    c.push_back({"PaperFig1", std::move(fig1), middle});
    for (int n : {4, 8, 12, 16}) c.push_back({"Cube" + std::to_string(n), hypercube_scene(n), 0});
    return c;
  }();
  return all;
}

// One scratch folder for the whole run (the memory children inherit it), removed at the end.
const fs::path& bench_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("ndrender-bench-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void set_counters(benchmark::State& state, const Case& c, std::size_t strokes) {
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["strokes"] = double(strokes);
  state.SetLabel(std::to_string(c.scene.image.width) + "x" + std::to_string(c.scene.image.height));
}

int all_cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

void BM_Ndrender(benchmark::State& state, int index, bool png, int threads) {
  const Case& c = cases()[index];
  const FrameRenderer renderer(c.scene);
  FrameWorkspace ws;
  Framebuffer fb;
  const fs::path path = bench_dir() / (c.name + ".png");
  for (auto _ : state) {
    renderer.render(c.frame, ws, fb, false, threads);
    if (png) write_frame(fb, path, {});
    benchmark::DoNotOptimize(fb.row(0));
  }
  set_counters(state, c, ws.list.size());
  // The pixels each frame restores to the background before drawing (framebuffer.h).
  state.counters["restored_px"] = double(fb.dirty_pixels());
}

void BM_Cairo(benchmark::State& state, int index, bool png) {
  const Case& c = cases()[index];
  const FrameRenderer renderer(c.scene);
  const std::vector<bench::CairoStroke> strokes = bench::cairo_strokes(renderer, c.frame);
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, c.scene.image.width, c.scene.image.height);
  cairo_t* cr = cairo_create(surface);
  const std::string path = (bench_dir() / (c.name + "_cairo.png")).string();
  for (auto _ : state) {
    bench::cairo_draw(cr, c.scene, strokes);
    cairo_surface_flush(surface);
    if (png) cairo_surface_write_to_png(surface, path.c_str());
    benchmark::DoNotOptimize(cairo_image_surface_get_data(surface));
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  set_counters(state, c, strokes.size());
}

void register_all() {
  for (int i = 0; i < static_cast<int>(cases().size()); ++i) {
    const std::string& name = cases()[i].name;
    for (bool png : {false, true}) {
      const std::string suffix = png ? "/RasterPng" : "/Raster";
      benchmark::RegisterBenchmark(("Ndrender/" + name + suffix).c_str(), BM_Ndrender, i, png, 1)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("Cairo/" + name + suffix).c_str(), BM_Cairo, i, png)
          ->Unit(benchmark::kMillisecond);
    }
    // One frame's tiles on every core (wall time is what counts here).
    benchmark::RegisterBenchmark(("NdrenderAllCores/" + name + "/Raster").c_str(), BM_Ndrender, i,
                                 false, all_cores())
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  bench::register_views(bench_dir());
}

// Keeps each benchmark's time per iteration for the ratio table.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double>
      seconds;  // CPU seconds per iteration (less disturbed than wall time on a shared machine)
  std::map<std::string, double> wall;  // wall seconds per iteration
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration && r.iterations > 0) {
        seconds[r.benchmark_name()] = r.GetAdjustedCPUTime() / 1e3;  // ms → s
        wall[r.benchmark_name()] = r.GetAdjustedRealTime() / 1e3;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

// Peak resident memory of a child process that renders one frame of `scene` to PNG.
double child_peak_rss_mib(const std::function<Scene()>& make_scene) {
  std::fflush(stdout);
  const pid_t pid = ::fork();
  if (pid == 0) {
    try {
      const Scene scene = make_scene();
      RenderOptions options;
      options.output_dir = bench_dir() / "memory";
      fs::create_directories(options.output_dir);
      options.frames = {0};
      options.threads = 1;
      render_animation(scene, options);
      ::_exit(0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "memory child: %s\n", e.what());
      ::_exit(1);
    }
  }
  int status = 0;
  struct rusage usage {};
  ::wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return usage.ru_maxrss / 1024.0;  // KiB → MiB
}

void print_summary(const RecordingReporter& rep, bool memory) {
  std::printf("\nper CPU second of one core:\n%-12s %-10s %12s %12s %10s\n", "scene", "stage",
              "ndrender fps", "cairo fps", "speed-up");
  double cube12_raster = 0, fig1_png = 0, fig1_raster = 0, cube4_raster = 0;
  for (const Case& c : cases()) {
    for (const char* stage : {"Raster", "RasterPng"}) {
      const auto ours = rep.seconds.find("Ndrender/" + c.name + "/" + stage);
      const auto theirs = rep.seconds.find("Cairo/" + c.name + "/" + stage);
      if (ours == rep.seconds.end() || theirs == rep.seconds.end()) continue;
      const double ratio = theirs->second / ours->second;
      std::printf("%-12s %-10s %12.1f %12.1f %9.2fx\n", c.name.c_str(), stage, 1 / ours->second,
                  1 / theirs->second, ratio);
      if (c.name == "Cube12" && std::string(stage) == "Raster") cube12_raster = ratio;
      if (c.name == "PaperFig1" && std::string(stage) == "RasterPng") fig1_png = ratio;
      if (c.name == "PaperFig1" && std::string(stage) == "Raster") fig1_raster = ratio;
      if (c.name == "Cube4" && std::string(stage) == "Raster") cube4_raster = ratio;
    }
  }
  std::printf(
      "\none frame's tiles on all %d cores (wall time) against cairo on one core (CPU time):\n",
      all_cores());
  for (const Case& c : cases()) {
    const auto ours = rep.wall.find("NdrenderAllCores/" + c.name + "/Raster/real_time");
    const auto theirs = rep.seconds.find("Cairo/" + c.name + "/Raster");
    if (ours == rep.wall.end() || theirs == rep.seconds.end()) continue;
    std::printf("%-12s %-10s %12.1f %12.1f %9.2fx\n", c.name.c_str(), "Raster", 1 / ours->second,
                1 / theirs->second, theirs->second / ours->second);
  }
  if (cube12_raster > 0) {
    std::printf("target: 12-cube raster >= 5x cairo: %.2fx %s\n", cube12_raster,
                cube12_raster >= 5 ? "PASS" : "FAIL");
    std::printf("target: 12-cube raster >= 10x cairo: %.2fx %s\n", cube12_raster,
                cube12_raster >= 10 ? "PASS" : "FAIL");
  }
  for (const auto& [name, ratio] :
       {std::pair{"default scene", fig1_raster}, {"4-cube", cube4_raster}}) {
    if (ratio > 0) {
      std::printf("target: %s raster >= 1.5x cairo: %.2fx %s\n", name, ratio,
                  ratio >= 1.5 ? "PASS" : "FAIL");
    }
  }
  if (fig1_png > 0) {
    std::printf("target: default scene with PNG >= 2x cairo: %.2fx %s\n", fig1_png,
                fig1_png >= 2 ? "PASS" : "FAIL");
  }
  bench::print_view_targets();
  if (memory) {
    const double m16 = child_peak_rss_mib([] { return hypercube_scene(16); });
    std::printf("peak RSS, one 1920x1080 frame of the 16-cube (render_animation, PNG): %.0f MiB\n",
                m16);
    const double m20 = child_peak_rss_mib(
        [] { return load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/hypercube_20d.json"); });
    std::printf(
        "peak RSS, one 1920x1080 frame of scenes/hypercube_20d.json (20-cube): %.0f MiB %s (target "
        "< 2048 MiB), %s (target <= 1024 MiB)\n",
        m20, m20 > 0 && m20 < 2048 ? "PASS" : "FAIL", m20 > 0 && m20 <= 1024 ? "PASS" : "FAIL");
  }
}

}  // namespace
}  // namespace ndr

int main(int argc, char** argv) {
  bool memory = true;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--skip-memory") == 0) {
      memory = false;
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  ndr::bench_dir();  // created before any child process
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  ndr::register_all();
  ndr::RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  ndr::print_summary(reporter, memory);
  std::error_code ec;
  std::filesystem::remove_all(ndr::bench_dir(), ec);
  return 0;
}
