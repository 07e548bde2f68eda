// Face benchmarks: frames per second of ndrender drawing translucent faces at
// 1920×1080, beside cairo (Debian's libcairo) filling the same projected polygons in painter's
// order (sorted far to near by their mean depth, one cairo_fill() each), in the same run:
//   - the 120-cell's 720 pentagons;
//   - the 8-cube's 1 792 squares;
// each twice: all faces in one colour, which ndrender composites exactly through the per-pixel
// transmittance (raster/face_transmittance.h, its fast path), and the faces in two alternating
// colours, which need the exact depth order at every pixel: the faces' k-buffer
// (raster/face_k_buffer.h: per 8 × 8 block the faces far to near, a few fragments kept per pixel,
// the A-buffer, raster/fragment_buffer.h, for the pixels out of order). cairo fills the same
// colours. Targets (CPU time of one core; the table at the end prints each case's ratio):
// one colour ≥ 2× cairo; two colours ≥ 1.5× cairo for the 120-cell and ≥ 1× for the 8-cube.
// Lit faces (face_shading flat and smooth, raster/face_lighting.h) in both colourings, against the
// same faces unlit in this run: lit faces take the k-buffer in either colouring, where unlit faces
// of one colour take the transmittance. Target: lit ≤ 1.3× the cost of unlit.
//
//   build/tests/bench/bench_faces
//
// Fairness: both sides draw faces only (no edges or dots), one flat colour per face (no depth
// cue), at the same opacity, on one core. ndrender's time includes projecting the frame, clipping
// and setting up the faces; cairo is handed the finished pixel polygons, already sorted. cairo
// blends in 8-bit sRGB and its painter's order is wrong wherever faces cross; ndrender blends in
// float linear light, exactly in depth order at every pixel (for one colour the order provably
// does not matter, so it keeps only the transmittance; for two it keeps each pixel in depth
// order).
#include <benchmark/benchmark.h>
#include <cairo.h>
#include <ndrender/core/srgb.h>
#include <ndrender/geometry/cell120.h>
#include <ndrender/geometry/hypercube.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/raster/depth_cue.h>
#include <ndrender/render/frame_renderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "generic_rotation.h"

namespace ndr {
namespace {

constexpr LinearRgb kFirst{0.2f, 0.45f, 0.85f}, kSecond{0.85f, 0.35f, 0.2f};

Scene faced_scene(const std::string& name, WireMesh mesh, FacedShape shape, float opacity,
                  bool two_colours, FaceShading shading = FaceShading::kNone) {
  const int n = static_cast<int>(mesh.vertices.rows());
  Scene scene;
  scene.name = name;
  scene.dim = n;
  scene.image.width = 1920;
  scene.image.height = 1080;
  scene.camera.steps.assign(n - 2, ProjectionStep{1.3, 3.0});
  SceneObject o;
  o.name = name;
  o.mesh = std::move(mesh);
  build_polytope_faces(o.mesh, shape, false);
  o.motion = PosePath({{0.0, {bench::generic_rotation(n), Eigen::VectorXd::Zero(n)}}});
  o.style.edge_width_px = 0;
  o.style.vertex_radius_px = 0;
  o.style.depth_cue = DepthCue::kNone;
  o.style.face_opacity = opacity;
  o.style.face_color = kFirst;
  o.style.face_shading = shading;
  if (two_colours) {
    for (std::size_t f = 0; f < o.mesh.faces.size(); ++f)
      o.face_colors.push_back(f % 2 ? kSecond : kFirst);
  }
  scene.objects.push_back(std::move(o));
  return scene;
}

struct Case {
  std::string name;
  Scene scene;
};

std::vector<Case>& cases() {
  static std::vector<Case> all = [] {
    std::vector<Case> c;
    for (const bool two : {false, true}) {
      const std::string colours = two ? "/2colours" : "/1colour";
      c.push_back({"Cell120" + colours,
                   faced_scene("cell120", make_120_cell(), FacedShape::kCell120, 0.25f, two)});
      c.push_back({"Cube8" + colours,
                   faced_scene("cube8", make_hypercube(8), FacedShape::kHypercube, 0.15f, two)});
    }
    // Lit faces (face_shading), in one colour and in two: against the same faces unlit in this
    // run.
    for (const bool two : {false, true}) {
      for (const FaceShading shading : {FaceShading::kFlat, FaceShading::kSmooth}) {
        const std::string lit = std::string(two ? "/2colours" : "/1colour") +
                                (shading == FaceShading::kFlat ? "/flat" : "/smooth");
        c.push_back({"Cell120" + lit, faced_scene("cell120", make_120_cell(), FacedShape::kCell120,
                                                  0.25f, two, shading)});
        c.push_back({"Cube8" + lit, faced_scene("cube8", make_hypercube(8), FacedShape::kHypercube,
                                                0.15f, two, shading)});
      }
    }
    return c;
  }();
  return all;
}

struct CairoPolygon {
  std::vector<std::pair<double, double>> corners;
  double depth = 0;
  LinearRgb color;
};

// The same projected (and clipped) polygons as ndrender fills, far to near by mean depth.
std::vector<CairoPolygon> cairo_polygons(const FrameRenderer& renderer) {
  const Scene& scene = renderer.scene();
  FrameWorkspace ws;
  renderer.project(0, ws);
  std::vector<CairoPolygon> out;
  std::vector<double> scratch, view;
  std::vector<ProjectedPoint> image;
  std::vector<PixelPoint> polygon;
  for (std::size_t f = 0; f < scene.objects[0].mesh.faces.size(); ++f) {
    ws.list.geometry.face(scene, renderer.chain(), renderer.framing(), 0, f, scratch, view, image,
                          polygon);
    if (polygon.size() < 3) continue;
    CairoPolygon p;
    const SceneObject& object = scene.objects[0];
    p.color = object.face_colors.empty() ? object.style.face_color : object.face_colors[f];
    for (const PixelPoint& q : polygon) p.corners.push_back({q.x, q.y}), p.depth += q.depth;
    p.depth /= static_cast<double>(polygon.size());
    out.push_back(std::move(p));
  }
  std::stable_sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.depth > b.depth; });
  return out;
}

const char* path_name(const Scene& scene) {
  if (one_face_color(scene)) return "transmittance";
  return "k-buffer";  // raster/face_k_buffer.h: several colours, or lit faces
}

void BM_Ndrender(benchmark::State& state, int index) {
  const Case& c = cases()[index];
  const FrameRenderer renderer(c.scene);
  FrameWorkspace ws;
  Framebuffer fb;
  for (auto _ : state) {
    renderer.render(0, ws, fb, false, 1);
    benchmark::DoNotOptimize(fb.row(0));
  }
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["faces"] = double(ws.list.faces.size());
  state.SetLabel(path_name(c.scene));
}

void BM_Cairo(benchmark::State& state, int index) {
  const Case& c = cases()[index];
  const FrameRenderer renderer(c.scene);
  const std::vector<CairoPolygon> polygons = cairo_polygons(renderer);
  const ObjectStyle& style = c.scene.objects[0].style;
  const LinearRgb bg = c.scene.image.background;
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, c.scene.image.width, c.scene.image.height);
  cairo_t* cr = cairo_create(surface);
  for (auto _ : state) {
    cairo_set_source_rgb(cr, srgb_encode(bg.r), srgb_encode(bg.g), srgb_encode(bg.b));
    cairo_paint(cr);
    for (const CairoPolygon& p : polygons) {
      cairo_set_source_rgba(cr, srgb_encode(p.color.r), srgb_encode(p.color.g),
                            srgb_encode(p.color.b), style.face_opacity);
      cairo_move_to(cr, p.corners[0].first, p.corners[0].second);
      for (std::size_t i = 1; i < p.corners.size(); ++i)
        cairo_line_to(cr, p.corners[i].first, p.corners[i].second);
      cairo_close_path(cr);
      cairo_fill(cr);
    }
    cairo_surface_flush(surface);
    benchmark::DoNotOptimize(cairo_image_surface_get_data(surface));
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["faces"] = double(polygons.size());
}

class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> seconds;  // CPU seconds per iteration
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0)
        seconds[r.benchmark_name()] = r.GetAdjustedCPUTime() / 1e3;  // ms → s
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace
}  // namespace ndr

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (int i = 0; i < static_cast<int>(ndr::cases().size()); ++i) {
    const std::string& name = ndr::cases()[i].name;
    benchmark::RegisterBenchmark(("Ndrender/" + name).c_str(), ndr::BM_Ndrender, i)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Cairo/" + name).c_str(), ndr::BM_Cairo, i)
        ->Unit(benchmark::kMillisecond);
  }
  ndr::RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nper CPU second of one core, 1920x1080, faces only:\n%-23s %-14s %12s %12s %10s\n",
              "scene", "ndrender path", "ndrender fps", "cairo fps", "speed-up");
  for (const auto& c : ndr::cases()) {
    const auto ours = reporter.seconds.find("Ndrender/" + c.name);
    const auto theirs = reporter.seconds.find("Cairo/" + c.name);
    if (ours == reporter.seconds.end() || theirs == reporter.seconds.end()) continue;
    const double ratio = theirs->second / ours->second;
    std::printf("%-23s %-14s %12.1f %12.1f %9.2fx", c.name.c_str(), ndr::path_name(c.scene),
                1 / ours->second, 1 / theirs->second, ratio);
    // Lit faces have their target against the same faces unlit (below), not against cairo.
    const bool lit =
        c.name.find("/flat") != std::string::npos || c.name.find("/smooth") != std::string::npos;
    if (lit) {
      std::printf("  (lit: target below)\n");
      continue;
    }
    const double target = c.name.find("/2colours") == std::string::npos ? 2.0
                          : c.name.rfind("Cell120", 0) == 0             ? 1.5
                                                                        : 1.0;
    std::printf("  target >= %.1fx: %s\n", target, ratio >= target ? "PASS" : "FAIL");
  }
  // Lit faces against the same faces unlit (the name without its shading), both ndrender.
  std::printf("\nlit faces against the same faces unlit, CPU time of one core, 1920x1080:\n");
  for (const auto& c : ndr::cases()) {
    const std::size_t lit = c.name.rfind('/');
    const std::string shading = c.name.substr(lit + 1);
    if (shading != "flat" && shading != "smooth") continue;
    const auto shaded = reporter.seconds.find("Ndrender/" + c.name);
    const auto plain = reporter.seconds.find("Ndrender/" + c.name.substr(0, lit));
    if (shaded == reporter.seconds.end() || plain == reporter.seconds.end()) continue;
    const double cost = shaded->second / plain->second;
    std::printf("%-22s %8.2f ms against %8.2f ms: %5.2fx the cost  target <= 1.3x: %s\n",
                c.name.c_str(), 1e3 * shaded->second, 1e3 * plain->second, cost,
                cost <= 1.3 ? "PASS" : "FAIL");
  }
  return 0;
}
