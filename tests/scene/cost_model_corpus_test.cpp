// The cost model against the process it models: for each scene of a corpus, the memory `ndrender
// check` estimates for rendering one frame at a time (scene/scene_limits.h) must be within
// kMaxRatio = 1.5× of the peak resident size (wait4's ru_maxrss) of
// `ndrender render SCENE --frames LAST --threads 1`, in either direction. The last frame: the
// estimate is of the frame that costs most, and trails have the most dots there.
//
// The corpus: scenes of the repository (cells, lit faces, slices, stereographic arcs, hidden
// lines, tours, trails, labels, Gaussians, OFF files, point data) and scenes written here where
// one part of the model dominates: wireframes of 2¹³ and 2¹⁴ vertices, faces of the 7- and 8-cube,
// the 600-cell's cells, mesh files of 20 000 and 50 000 vertices with their edges and faces (the
// JSON tree), 50 000 points from a CSV file, 256 trails over 1 000 frames and a 3000×2000
// framebuffer. Each is scaled down so that the whole corpus runs in well under a minute.
//
// The model is of the release program: under AddressSanitizer every allocation is shadowed and
// padded, so the test is skipped in a sanitizer build.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace ndr {
namespace {
namespace fs = std::filesystem;

constexpr double kMaxRatio = 1.5;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

struct ProcessRun {
  int status = -1;
  double peak_bytes = 0;  // ru_maxrss
  std::string output;     // stdout and stderr
};

// Runs ndrender with `args`, its output into `log`, under GNU time (/usr/bin/time, Debian's
// "time"), which reports its child's peak resident size. Not this process's own wait4(): a child
// spawned from here starts as a copy of this address space, and its ru_maxrss keeps that size.
ProcessRun run_ndrender(const std::vector<std::string>& args, const fs::path& log) {
  const fs::path peak = log.string() + ".peak";
  std::vector<std::string> all{"/usr/bin/time", "-f", "%M", "-o", peak.string(), NDRENDER_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  ProcessRun run;
  if (::posix_spawn(&pid, all[0].c_str(), &actions, nullptr, argv.data(), environ) == 0)
    ::waitpid(pid, &run.status, 0);
  posix_spawn_file_actions_destroy(&actions);
  std::ifstream kib(peak);
  double k = 0;
  if (kib >> k) run.peak_bytes = k * 1024.0;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  run.output = text.str();
  return run;
}

// "…, 60 frames at 24 fps, …" → 60.
int frame_count(const std::string& check_output) {
  static const std::regex frames(R"(, ([0-9][0-9 ]*) frames? at )");
  std::smatch m;
  if (!std::regex_search(check_output, m, frames)) return 0;
  std::string digits = m[1];
  digits.erase(std::remove(digits.begin(), digits.end(), ' '), digits.end());
  return std::stoi(digits);
}

// "about 25 MiB of memory to render one frame at a time" → bytes; -1 when absent.
double estimated_bytes(const std::string& check_output) {
  static const std::regex about(R"(about ([0-9.]+) (bytes|KiB|MiB|GiB) of memory to render one)");
  std::smatch m;
  if (!std::regex_search(check_output, m, about)) return -1;
  const std::string unit = m[2];
  const double scale = unit == "bytes" ? 1
                       : unit == "KiB" ? 1024
                       : unit == "MiB" ? 1 << 20
                                       : 1 << 30;
  return std::stod(m[1]) * scale;
}

std::string rotations(int n) {
  std::string r;
  for (int i = 1; i < n; ++i)
    r += (r.empty() ? "" : ", ") +
         ("[0, " + std::to_string(i) + ", " + std::to_string(10 + 3 * i) + "]");
  for (int i = 2; i < n; ++i)
    r += ", [1, " + std::to_string(i) + ", " + std::to_string(7 + 2 * i) + "]";
  return "[" + r + "]";
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

std::string scene(int n, const std::string& object, int width = 640, int height = 480,
                  int frames = 1) {
  return "{\"dim\": " + std::to_string(n) +
         ", \"animation\": {\"frames\": " + std::to_string(frames) +
         "}, \"image\": {\"width\": " + std::to_string(width) +
         ", \"height\": " + std::to_string(height) +
         "}, \"camera\": {\"eye_distance\": 3}, \"objects\": [" + object + "]}";
}

std::string posed(const std::string& shape, const std::string& rest, int n) {
  return "{\"shape\": " + shape + rest +
         ", \"keys\": [{\"frame\": 0, \"rotations\": " + rotations(n) + "}]}";
}

// A 5-D mesh as a modeller writes one: a torus-like surface of `u` × `v` vertices, its grid
// lines as edges and its grid cells as quadrilateral faces.
void write_mesh_scene(const fs::path& p, int u, int v) {
  std::string vertices, edges, faces;
  char number[96];
  const auto at = [&](int i, int j) { return std::to_string((i % u) * v + j % v); };
  for (int i = 0; i < u; ++i)
    for (int j = 0; j < v; ++j) {
      const double a = 2 * M_PI * i / u, b = 2 * M_PI * j / v;
      std::snprintf(number, sizeof number, "%s[%.5f, %.5f, %.5f, %.5f, %.5f]",
                    vertices.empty() ? "" : ", ", 0.7 * std::cos(a), 0.7 * std::sin(a),
                    0.4 * std::cos(b), 0.4 * std::sin(b), 0.2 * std::sin(a + b));
      vertices += number;
      edges += (edges.empty() ? "[" : ", [") + at(i, j) + ", " + at(i + 1, j) + "], [" + at(i, j) +
               ", " + at(i, j + 1) + "]";
      faces += (faces.empty() ? "[" : ", [") + at(i, j) + ", " + at(i + 1, j) + ", " +
               at(i + 1, j + 1) + ", " + at(i, j + 1) + "]";
    }
  const std::string shape = "{\"type\": \"mesh\", \"vertices\": [" + vertices + "], \"edges\": [" +
                            edges + "], \"faces\": [" + faces + "]}";
  write(p, scene(5, posed(shape, ", \"style\": {\"face_opacity\": 0.1}", 5)));
}

void write_point_scene(const fs::path& p, int count, std::mt19937& random) {
  std::normal_distribution<double> g;
  std::string text = "x0,x1,x2,x3,x4,x5,x6,x7,class\n";
  char number[32];
  for (int k = 0; k < count; ++k) {
    for (int i = 0; i < 8; ++i) {
      std::snprintf(number, sizeof number, "%.5f,", g(random));
      text += number;
    }
    text += "c" + std::to_string(k % 4) + "\n";
  }
  write(p.parent_path() / "points.csv", text);
  write(p, scene(8,
                 posed("{\"type\": \"points\", \"file\": \"points.csv\", \"color_by\": \"class\"}",
                       ", \"style\": {\"vertex_radius\": 1.5}", 8),
                 1920, 1080));
}

// The corpus, written into `dir`; each entry a scene file.
std::vector<fs::path> corpus(const fs::path& dir) {
  std::vector<fs::path> scenes;
  const fs::path repo = fs::path(NDRENDER_SOURCE_DIR) / "scenes";
  for (const char* name :
       {"cell120_cells", "lit_cell120", "slice_24cell", "stereographic_120cell", "hidden_5cube",
        "tour_6d_clusters", "paper_fig1", "labelled_4cube", "simplex_5d_faces", "off_polytope",
        "gaussians_4d", "spline_4d", "points_6d_clusters", "schlegel_4cube", "dash_24cell"})
    scenes.push_back(repo / (std::string(name) + ".json"));
  const auto add = [&](const std::string& name, const std::string& text) {
    scenes.push_back(dir / (name + ".json"));
    write(scenes.back(), text);
  };
  for (int n : {13, 14})
    add("cube" + std::to_string(n),
        scene(n, posed("\"hypercube\"", ", \"style\": {\"opacity\": 0.3}", n)));
  for (int n : {7, 8})
    add("cube" + std::to_string(n) + "_faces",
        scene(n, posed("\"hypercube\"", ", \"style\": {\"face_opacity\": 0.2}", n)));
  add("cell600_cells",
      scene(4, posed("\"600-cell\"", ", \"style\": {\"face_opacity\": 0.2, \"cell_shrink\": 0.3}",
                     4)));
  add("trails_8cube",
      scene(
          8,
          "{\"shape\": \"hypercube\", \"trails\": [{\"vertices\": [" +
              [] {
                std::string v;
                for (int i = 0; i < 256; ++i) v += (i ? ", " : "") + std::to_string(i);
                return v;
              }() +
              "], \"every\": 1}], \"keys\": [{\"frame\": 0, \"rotations\": " + rotations(8) +
              "}, {\"frame\": 999, \"rotations\": [[0, 1, 170], [2, 3, 90]]}]}",
          640, 480, 1000));
  add("big_image", scene(4, "{\"shape\": \"24-cell\"}", 3000, 2000));
  std::mt19937 random(7);
  for (const auto [u, v] : {std::pair{200, 100}, std::pair{250, 200}}) {
    scenes.push_back(dir / ("mesh" + std::to_string(u * v) + ".json"));
    write_mesh_scene(scenes.back(), u, v);
  }
  scenes.push_back(dir / "points.json");
  write_point_scene(scenes.back(), 50000, random);
  return scenes;
}

TEST(CostModelCorpus, EstimateWithinOneAndAHalfOfThePeak) {
  if (kSanitized) GTEST_SKIP() << "the cost model is of the release program, not of ASan's";
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "tests" / "cost_model_corpus";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<fs::path> scenes = corpus(dir);
  ASSERT_GE(scenes.size(), 20u);
  std::printf("%-24s %12s %12s %7s\n", "scene", "estimate", "peak", "ratio");
  for (const fs::path& s : scenes) {
    const std::string name = s.stem().string();
    const ProcessRun check = run_ndrender({"check", s.string()}, dir / (name + ".check.txt"));
    ASSERT_EQ(check.status, 0) << name << ": " << check.output;
    const double estimate = estimated_bytes(check.output);
    ASSERT_GT(estimate, 0) << name << ": no estimate in " << check.output;
    const int frames = frame_count(check.output);
    ASSERT_GT(frames, 0) << name << ": no frame count in " << check.output;
    const int last = frames - 1;
    const fs::path out = dir / name;
    const ProcessRun render = run_ndrender({"render", s.string(), "--frames", std::to_string(last),
                                            "--threads", "1", "-q", "-o", out.string()},
                                           dir / (name + ".render.txt"));
    ASSERT_EQ(render.status, 0) << name << ": " << render.output;
    ASSERT_GT(render.peak_bytes, 0) << name;
    const double ratio = estimate / render.peak_bytes;
    std::printf("%-24s %9.1f MiB %9.1f MiB %7.2f\n", name.c_str(), estimate / (1 << 20),
                render.peak_bytes / (1 << 20), ratio);
    EXPECT_LE(ratio, kMaxRatio) << name << ": the estimate is too high";
    EXPECT_GE(ratio, 1 / kMaxRatio) << name << ": the estimate is too low";
    fs::remove_all(out);
  }
}

}  // namespace
}  // namespace ndr
