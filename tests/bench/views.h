#pragma once
// The views of bench_render: the 120-cell at 1920×1080 sliced, in stereographic projection and
// with lit faces, each against its baseline, the plain projection of the same object, timed in
// the same benchmark. Each iteration draws one frame of the baseline and the same frame of the
// view, each timed by the thread's CPU clock (less disturbed than wall time on a shared machine),
// so both see the same load; the frame advances every iteration (the slice sweeps, the object
// turns), and each case draws each of the 48 frames twice, so that its mean is over the whole
// sweep (a slice's cost depends on where the cut is). Counters: ms and base_ms (CPU ms a frame),
// x_base = ms / base_ms, and for the slice cut_ms, its draw list alone (the cut, the projection and
// the depth sort). Targets:
//   slice            ≤ 5 ms a frame, cut plus draw;
//   stereographic    ≤ 3× the perspective projection of the same 120-cell (its edges as arcs,
//                    projection/arc_curve.h, against straight edges);
//   lit faces        flat and smooth ≤ 1.3× the same faces unlit.
#include <benchmark/benchmark.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_loader.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ndr::bench {

inline double thread_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// A 4-D scene of the 120-cell at 1920×1080, turning over 48 frames, with `camera` and `object`
// (the object's JSON members after "shape" and "keys").
inline std::string cell120_scene(const std::string& camera, const std::string& object) {
  return R"({"dim": 4, "animation": {"frames": 48, "fps": 24},
  "image": {"width": 1920, "height": 1080}, "camera": {)" +
         camera + R"(}, "objects": [{"shape": "120-cell",
  "keys": [{"frame": 0, "rotations": [[0, 1, 20], [1, 2, 25], [0, 3, 10]]},
           {"frame": 47, "rotations": [[0, 1, 80], [1, 2, 25], [0, 3, 40]]}])" +
         (object.empty() ? "" : ", " + object) + "}]}";
}

struct ViewCase {
  std::string name;
  std::string view, baseline;  // scene JSON
  double target;               // ≤ ms a frame (absolute), or ≤ ratio
  bool absolute;
};

inline const std::vector<ViewCase>& view_cases() {
  // The slice's section and the plain 120-cell in slice_24cell.json's section style.
  const std::string section_style =
      R"("style": {"edge_color": "#ffd27f", "edge_width": 2, "vertex_color": "#ffffff",
         "vertex_radius": 2.5, "face_color": "#ff8c40", "face_opacity": 0.35})";
  const std::string slice =
      R"("slice": {"normal": [0, 0, 0, 1], "keys": [{"frame": 0, "offset": -0.95},
                                                    {"frame": 47, "offset": 0.95}]})";
  // stereographic_120cell.json's edges.
  const std::string arc_style =
      R"("style": {"edge_color": "#9fd8ff", "edge_width": 1.2, "vertex_radius": 0,
         "depth_cue": "hue", "depth_color": "#ff7f50", "depth_cue_strength": 0.8})";
  const auto faces = [](const char* shading) {
    return std::string(R"("style": {"edge_width": 0, "vertex_radius": 0, "depth_cue": "none",
         "face_color": "#3373d9", "face_opacity": 0.25, "face_shading": ")") +
           shading + "\"}";
  };
  static const std::vector<ViewCase> all = {
      {"Slice", cell120_scene(R"("eye_distance": 3)", section_style + ", " + slice),
       cell120_scene(R"("eye_distance": 3)", section_style), 5.0, true},
      {"Stereographic",
       cell120_scene(R"("projection": "stereographic", "eye_distance": 14)", arc_style),
       cell120_scene(R"("eye_distance": 3)", arc_style), 3.0, false},
      {"LitFlat", cell120_scene(R"("eye_distance": 3)", faces("flat")),
       cell120_scene(R"("eye_distance": 3)", faces("none")), 1.3, false},
      {"LitSmooth", cell120_scene(R"("eye_distance": 3)", faces("smooth")),
       cell120_scene(R"("eye_distance": 3)", faces("none")), 1.3, false},
  };
  return all;
}

struct ViewResult {
  double ms = 0, base_ms = 0, cut_ms = 0;
};
inline std::map<std::string, ViewResult>& view_results() {
  static std::map<std::string, ViewResult> results;
  return results;
}

inline Scene load_scene_text(const std::filesystem::path& dir, const std::string& name,
                             const std::string& json) {
  const std::filesystem::path path = dir / (name + ".json");
  std::ofstream(path) << json;
  return load_scene(path, 1);
}

inline void view_benchmark(benchmark::State& state, const ViewCase& c,
                           const std::filesystem::path& dir) {
  const Scene view = load_scene_text(dir, c.name, c.view);
  const Scene base = load_scene_text(dir, c.name + "_baseline", c.baseline);
  const FrameRenderer view_renderer(view), base_renderer(base);
  FrameWorkspace ws, ws_base;  // a workspace belongs to one renderer's scene
  Framebuffer fb_view(view.image.width, view.image.height, false, view_renderer.background()),
      fb_base;
  double seconds = 0, base_seconds = 0, cut_seconds = 0;
  int frame = 0;
  std::size_t items = 0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    base_renderer.render(frame, ws_base, fb_base, false, 1);
    const double t1 = thread_seconds();
    view_renderer.project(frame, ws, FrameRenderer::DrawOrder::kAny);  // as render() does
    const double t2 = thread_seconds();
    view_renderer.rasterize(ws, fb_view, 1);
    const double t3 = thread_seconds();
    benchmark::DoNotOptimize(fb_view.row(0));
    benchmark::DoNotOptimize(fb_base.row(0));
    base_seconds += t1 - t0;
    cut_seconds += t2 - t1;
    seconds += t3 - t1;
    items += ws.list.size();
    frame = (frame + 1) % view.animation.frame_count;
  }
  const double n = double(state.iterations());
  ViewResult r{1e3 * seconds / n, 1e3 * base_seconds / n, 1e3 * cut_seconds / n};
  state.counters["ms"] = r.ms;
  state.counters["base_ms"] = r.base_ms;
  state.counters["x_base"] = r.ms / r.base_ms;
  if (c.name == "Slice") state.counters["cut_ms"] = r.cut_ms;
  state.counters["items"] = double(items) / n;
  state.SetLabel("1920x1080, against the plain projection");
  view_results()[c.name] = r;
}

inline void register_views(const std::filesystem::path& dir) {
  for (const ViewCase& c : view_cases()) {
    benchmark::RegisterBenchmark(("Views/Cell120/" + c.name).c_str(),
                                 [&c, dir](benchmark::State& s) { view_benchmark(s, c, dir); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(2 * 48);  // two sweeps: every frame twice, whatever the load
  }
}

inline void print_view_targets() {
  for (const ViewCase& c : view_cases()) {
    const auto it = view_results().find(c.name);
    if (it == view_results().end()) continue;
    const ViewResult& r = it->second;
    const double value = c.absolute ? r.ms : r.ms / r.base_ms;
    std::printf(
        "target: 120-cell %s at 1920x1080 %s %.2f%s: %.2f ms a frame against %.2f ms plain "
        "(%.2fx) %s\n",
        c.name.c_str(), "<=", c.target, c.absolute ? " ms" : "x", r.ms, r.base_ms, r.ms / r.base_ms,
        value <= c.target ? "PASS" : "FAIL");
  }
}

}  // namespace ndr::bench
