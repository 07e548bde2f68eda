// bench_video: the default scene (paper_fig1, 960×720, 60 frames) straight to mp4 through
// render --video's pipe (render_video), against the way without it: render the PNG frames, then run
// ffmpeg on them with the same encoder settings. Wall time (the encoder is a child process, whose
// CPU time the parent's clock does not see), both on every core; the ratio is printed at the end
// (the target: streaming is faster).
//
//   build/tests/bench/bench_video
#include <benchmark/benchmark.h>
#include <ndrender/encode/video_encoder.h>
#include <ndrender/render/render_animation.h>
#include <ndrender/render/render_video.h>
#include <ndrender/scene/scene_loader.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using ndr::RenderOptions;
using ndr::Scene;

double g_stream_seconds = 0;
double g_files_seconds = 0;

const Scene& default_scene() {
  static const Scene scene =
      ndr::load_scene(std::string(NDRENDER_SOURCE_DIR) + "/scenes/paper_fig1.json");
  return scene;
}

fs::path work_dir() {
  static const fs::path dir = fs::temp_directory_path() / "ndrender_bench_video";
  fs::create_directories(dir);
  return dir;
}

RenderOptions all_frames(const Scene& scene) {
  RenderOptions options;
  for (int f = 0; f < scene.animation.frame_count; ++f) options.frames.push_back(f);
  return options;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_StreamToMp4(benchmark::State& state) {
  const Scene& scene = default_scene();
  ndr::VideoOutput video;
  video.file = work_dir() / "stream.mp4";
  video.ffmpeg = ndr::require_ffmpeg();
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    RenderOptions options = all_frames(scene);
    options.write_files = false;
    ndr::render_video(scene, options, video);
    total += seconds_since(start);
  }
  g_stream_seconds = total / double(state.iterations());
}

void BM_PngFramesThenFfmpeg(benchmark::State& state) {
  const Scene& scene = default_scene();
  const fs::path frames = work_dir() / "frames";
  fs::create_directories(frames);
  const std::string ffmpeg = ndr::require_ffmpeg().string();
  const std::string out = (work_dir() / "files.mp4").string();
  // The same encoder settings as render --video (video_format.cpp), reading the PNG sequence.
  std::vector<std::string> args{
      ffmpeg,
      "-hide_banner",
      "-nostdin",
      "-v",
      "error",
      "-y",
      "-framerate",
      "30",
      "-i",
      (frames / "frame_%04d.png").string(),
      "-vf",
      "scale=out_color_matrix=bt709:out_range=tv:flags=bicubic+accurate_rnd+full_chroma_int",
      "-c:v",
      "libx264",
      "-preset",
      "medium",
      "-tune",
      "animation",
      "-crf",
      "16",
      "-pix_fmt",
      "yuv420p",
      "-colorspace",
      "bt709",
      "-color_primaries",
      "bt709",
      "-color_trc",
      "bt709",
      "-color_range",
      "tv",
      "-movflags",
      "+faststart",
      "-f",
      "mp4",
      out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    RenderOptions options = all_frames(scene);
    options.output_dir = frames;
    ndr::render_animation(scene, options);
    pid_t pid = 0;
    if (posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
      state.SkipWithError("cannot start ffmpeg");
      return;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("ffmpeg failed");
      return;
    }
    total += seconds_since(start);
  }
  g_files_seconds = total / double(state.iterations());
}

BENCHMARK(BM_StreamToMp4)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_PngFramesThenFfmpeg)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_stream_seconds > 0 && g_files_seconds > 0) {
    std::printf(
        "\npaper_fig1 960x720, 60 frames to mp4: streamed %.2f s, PNG frames + ffmpeg %.2f s: "
        "streaming is %.2fx as fast (target > 1)\n",
        g_stream_seconds, g_files_seconds, g_files_seconds / g_stream_seconds);
  }
  std::error_code ec;
  fs::remove_all(work_dir(), ec);
  return 0;
}
