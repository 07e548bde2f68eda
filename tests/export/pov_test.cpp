// Tests of the POV-Ray side with POV-Ray itself: the matched camera puts points where ndrender's
// last step and framing put them, degenerate strokes never reach povray, and failures name the
// frame and povray's message. Each povray run is ~0.7 s (mostly start-up), so images are tiny.
#include <gtest/gtest.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/export/pov_camera.h>
#include <ndrender/export/pov_exporter.h>
#include <ndrender/export/pov_scene_writer.h>
#include <ndrender/export/povray_runner.h>
#include <ndrender/scene/scene_loader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "image_masks.h"

namespace ndr {
namespace {
namespace fs = std::filesystem;

fs::path out_dir(const std::string& name) {
  const fs::path d = fs::path(NDRENDER_BINARY_DIR) / "tests" / "export" / "out" / "pov_unit" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

PovFrame dots_frame(const PovLastStep& step, const PovImageFraming& fr,
                    const std::vector<Eigen::Vector3d>& points, double radius_px) {
  PovFrame f;
  f.title = "camera test";
  f.width = fr.width;
  f.height = fr.height;
  f.background = {0, 0, 0};
  f.camera = match_pov_camera(step, fr);
  for (const auto& p : points)
    f.dots.push_back({p, pixels_to_world(step, fr, p, radius_px), {1, 1, 1, 0}});
  return f;
}

// Renders the dots and checks each dot's ink centroid, in a window around where ndrender's
// projection puts it, against pov_pixel_of().
void expect_dots_at_projection(const std::string& name, const PovLastStep& step,
                               const PovImageFraming& fr) {
  const std::vector<Eigen::Vector3d> points{
      {0.0, 0.0, 0.0}, {0.9, 0.5, 0.7}, {-0.8, -0.4, -0.6}, {0.7, -0.6, 0.2}};
  const fs::path dir = out_dir(name);
  write_file_atomically(dir / "dots.pov", pov_source(dots_frame(step, fr, points, 2.0)));
  PovrayOptions options;
  options.width = fr.width;
  options.height = fr.height;
  options.quality = {"+A0.0", "+AM2", "+R3"};  // every pixel supersampled: a stable centroid
  run_povray({{0, dir / "dots.pov", dir / "dots.png"}}, options);
  const test::Image im = test::read_image(dir / "dots.png");
  for (const auto& p : points) {
    const Eigen::Vector2d want = pov_pixel_of(step, fr, p);
    ASSERT_TRUE(want.x() > 6 && want.x() < fr.width - 6 && want.y() > 6 && want.y() < fr.height - 6)
        << want.transpose();
    double total = 0, sx = 0, sy = 0;
    for (int y = int(want.y()) - 5; y <= int(want.y()) + 5; ++y) {
      for (int x = int(want.x()) - 5; x <= int(want.x()) + 5; ++x) {
        const double v = im.at(x, y, 0);
        total += v;
        sx += v * (x + 0.5);
        sy += v * (y + 0.5);
      }
    }
    ASSERT_GT(total, 1.0) << "no dot near " << want.transpose();
    // Tolerance 0.15 px: a sphere's perspective image is an ellipse whose centre lies farther out
    // than the centre's image by a factor 1 + (ρ/w)² ≈ 1.002 here (≤ 0.1 px at 50 px off-axis),
    // plus supersampling noise of a few hundredths. An error in the camera (a swapped sign, a
    // half-pixel offset, a wrong scale) moves dots by ≥ 0.5 px.
    EXPECT_NEAR(sx / total, want.x(), 0.15) << name << " point " << p.transpose();
    EXPECT_NEAR(sy / total, want.y(), 0.15) << name << " point " << p.transpose();
  }
}

TEST(PovCamera, PerspectiveMatchesLastStepAndFraming) {
  // Off-centre framing: the centre c is not the image-plane origin, so direction is oblique.
  expect_dots_at_projection("perspective", {true, 1.5, 4.0}, {96, 72, 40.0, {0.12, -0.07}});
}

TEST(PovCamera, OrthographicMatchesLastStepAndFraming) {
  expect_dots_at_projection("orthographic", {false, 0.8, 4.0}, {96, 72, 45.0, {-0.1, 0.05}});
}

TEST(PovCamera, FormulaMapsPixelRaysOntoTheFraming) {
  // Without POV-Ray: the ray through pixel centre (px, py) is direction + u·right + v·up,
  // u = px/W − ½, v = ½ − py/H; a point on it must project back to (px, py).
  const PovLastStep step{true, 2.0, 3.0};
  const PovImageFraming fr{160, 120, 40.0, {0.3, -0.2}};
  const PovCamera cam = match_pov_camera(step, fr);
  for (double px : {0.5, 31.5, 159.5}) {
    for (double py : {0.5, 77.5, 119.5}) {
      const Eigen::Vector3d ray =
          cam.direction + (px / 160 - 0.5) * cam.right + (0.5 - py / 120) * cam.up;
      const Eigen::Vector3d p = cam.location + 1.7 * ray;
      const Eigen::Vector2d back = pov_pixel_of(step, fr, p);
      EXPECT_NEAR(back.x(), px, 1e-9);
      EXPECT_NEAR(back.y(), py, 1e-9);
    }
  }
}

TEST(PovSceneWriter, SkipsDegenerateStrokesAndPovrayAcceptsTheRest) {
  PovFrame f = dots_frame({true, 1, 3}, {64, 48, 20, {0, 0}}, {}, 1);
  f.strokes.push_back({{0, 0, 0}, {0, 0, 0}, 0.01, 0.01, {}});  // zero length
  f.strokes.push_back({{0, 0, 0}, {1, 0, 0}, 0.0, 0.0, {}});    // zero radius
  f.strokes.push_back(
      {{-1, 0, 0}, {1, 0.5, 0.5}, 0.02, 0.03, {1, 0, 0, 0.5}});              // a translucent cone
  f.strokes.push_back({{-1, -1, 0}, {1, -1, 0}, 0.02, 0.02, {0, 1, 0, 0}});  // a cylinder
  EXPECT_TRUE(is_degenerate(f.strokes[0]));
  EXPECT_TRUE(is_degenerate(f.strokes[1]));
  const std::string src = pov_source(f);
  EXPECT_EQ(src.find("cylinder { <0, 0, 0>, <0, 0, 0>"), std::string::npos);
  EXPECT_NE(src.find("cone {"), std::string::npos);
  EXPECT_NE(src.find("rgbt"), std::string::npos);
  const fs::path dir = out_dir("degenerate");
  write_file_atomically(dir / "frame_0000.pov", src);
  PovrayOptions o;
  o.width = 64;
  o.height = 48;
  EXPECT_NO_THROW(run_povray({{0, dir / "frame_0000.pov", dir / "frame_0000.png"}}, o));
  EXPECT_TRUE(fs::exists(dir / "frame_0000.png"));
}

// Layers of white squares (two triangles each, α each) in front of a black background: POV-Ray
// must show 1 − (1 − α)^layers in linear light, the "over" of all of them (a triangle is one
// surface: transmit 1 − α). Ten layers pass only with max_trace_level raised (POV-Ray's default,
// 5, would stop at 1 − 0.7⁵ = 0.83).
double centre_of_layers(const std::string& name, int layers, float alpha) {
  PovFrame f = dots_frame({true, 1, 3}, {48, 36, 20, {0, 0}}, {}, 1);
  PovMesh m;
  for (int l = 0; l < layers; ++l) {
    const double z = 0.1 * l;
    const auto b = static_cast<std::uint32_t>(m.vertices.size());
    for (auto [x, y] : {std::pair{-3.0, -3.0}, {3.0, -3.0}, {3.0, 3.0}, {-3.0, 3.0}})
      m.vertices.emplace_back(x, y, z);
    m.triangles.push_back({b, b + 1, b + 2});
    m.triangles.push_back({b, b + 2, b + 3});
    m.colors.insert(m.colors.end(), 2, PovColor{1, 1, 1, 1 - alpha});
  }
  m.vertices.emplace_back(0, 0, 0);  // a degenerate triangle, which the writer leaves out
  m.triangles.push_back({0, 0, static_cast<std::uint32_t>(m.vertices.size() - 1)});
  m.colors.push_back({1, 0, 0, 0});
  f.meshes.push_back(m);
  const fs::path dir = out_dir(name);
  const std::string src = pov_source(f);
  EXPECT_NE(src.find("mesh2 {"), std::string::npos);
  EXPECT_NE(src.find("max_trace_level 256"), std::string::npos);
  EXPECT_NE(src.find("face_indices { " + std::to_string(2 * layers) + ","), std::string::npos);
  write_file_atomically(dir / "layers.pov", src);
  PovrayOptions o;
  o.width = 48;
  o.height = 36;
  run_povray({{0, dir / "layers.pov", dir / "layers.png"}}, o);
  const test::Image im = test::to_linear(test::read_image(dir / "layers.png"));
  return im.at(24, 18, 0);
}

TEST(PovSceneWriter, TranslucentFacesCompositeAsOver) {
  // Tolerance 0.006: one 8-bit sRGB step is ≤ 0.0045 in linear light at these levels.
  EXPECT_NEAR(centre_of_layers("one_layer", 1, 0.4f), 0.4, 0.006);
  EXPECT_NEAR(centre_of_layers("ten_layers", 10, 0.3f), 1 - std::pow(0.7, 10), 0.006);
}

TEST(PovrayRunner, FailedFrameNamesTheFrameAndPovraysMessage) {
  const fs::path dir = out_dir("failure");
  write_file_atomically(dir / "frame_0006.pov",
                        "#version 3.7;\nsphere { <0,0,0>, 1 pigment { rgb 1 } }\n");
  write_file_atomically(dir / "frame_0007.pov",
                        "#version 3.7;\ncylinder { <0,0,0>, <0,0,0>, 1 }\n");
  PovrayOptions o;
  o.width = 32;
  o.height = 24;
  try {
    run_povray({{6, dir / "frame_0006.pov", dir / "frame_0006.png"},
                {7, dir / "frame_0007.pov", dir / "frame_0007.png"}},
               o);
    FAIL() << "expected an OutputError";
  } catch (const OutputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("frame 7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("egenerate"), std::string::npos) << msg;  // povray's own words
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line";
  }
  EXPECT_TRUE(fs::exists(dir / "frame_0006.png"));   // the good frame is kept
  EXPECT_FALSE(fs::exists(dir / "frame_0007.png"));  // no broken frame
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().rfind(".", 0), std::string::npos)
        << "temporary left: " << e.path();
  }
}

TEST(PovrayRunner, MissingPovrayIsAnOutputFailure) {
  ::setenv("NDRENDER_POVRAY", "/nonexistent/povray", 1);
  EXPECT_FALSE(find_povray().has_value());
  try {
    run_povray({}, {});
    FAIL() << "expected an OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.code(), ExitCode::kOutputFailed);
    EXPECT_EQ(e.path(), "--render");
    EXPECT_EQ(e.message(), "NDRENDER_POVRAY=/nonexistent/povray is not an executable");
  }
  ::unsetenv("NDRENDER_POVRAY");
  EXPECT_TRUE(find_povray().has_value()) << "povray is installed by renderer/tools/setup.sh";
}

TEST(PovrayRunner, ErrorMessageKeepsErrorLinesOnOneLine) {
  const std::string log =
      "povray: cannot open the user configuration file /root/.povray/3.7/povray.conf: No such "
      "file\n"
      "Persistence of Vision(tm) Ray Tracer Version 3.7.0.10.unofficial\n"
      "File 'x.pov' line 2: Possible Parse Error: Degenerate cylinder, base point = apex point.\n"
      "Fatal error in parser: Cannot parse input.\n"
      "Render failed\n";
  EXPECT_EQ(
      povray_error_message(log),
      "File 'x.pov' line 2: Possible Parse Error: Degenerate cylinder, base point = apex point.; "
      "Fatal error in parser: Cannot parse input.");
  EXPECT_EQ(povray_error_message(""), "no message");
}

// Strings that try to leave a `//` comment of SDL and run directives: a newline, a carriage
// return, a form feed, NEL and LINE SEPARATOR (in UTF-8), a quote and a backslash, a block
// comment's end, and bytes that are not UTF-8. `target` is where the directives would write.
std::vector<std::string> sdl_injections(const fs::path& target) {
  const std::string directives =
      "#fopen F \"" + target.string() + "\" write #write(F,\"pwned\\n\") #fclose F #declare X=1;";
  return {"x\n" + directives + "\n//", "x\r" + directives,           "x\f" + directives,
          "x\xc2\x85" + directives,    "x\xe2\x80\xa8" + directives, "x\" " + directives + " \\",
          "*/ " + directives,          "\xff\xfe\n" + directives};
}

// A small scene from a file, with every string that can reach a .pov (the scene's name, its
// source path, every object's name) replaced by `text`: the writer must be safe whatever the
// scene parser lets through.
Scene hostile_scene(const fs::path& dir, const std::string& text) {
  const fs::path file = dir / "scene.json";
  std::ofstream(file)
      << R"({"dim": 4, "animation": {"frames": 2}, "image": {"width": 32, "height": 24},
    "objects": [{"name": "a", "shape": "hypercube", "trails": [{"vertices": [0]}]},
                {"name": "b", "shape": "simplex"}]})";
  Scene scene = load_scene(file);
  scene.name = text;
  scene.source_path = text;
  for (SceneObject& object : scene.objects) object.name = text;
  return scene;
}

// Every '#' in a .pov is on one of the exporter's own directive lines.
void expect_only_own_directives(const fs::path& pov) {
  std::ifstream in(pov, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream lines(text);
  int comments = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(line.find('\r'), std::string::npos) << pov;
    if (line.rfind("//", 0) == 0) {
      ++comments;
      EXPECT_EQ(line.find('#'), std::string::npos) << "a directive inside a comment: " << line;
      continue;
    }
    if (line.find('#') == std::string::npos) continue;
    EXPECT_TRUE(line == "#version 3.7;" || line.rfind("#declare StrokeFinish = finish {", 0) == 0)
        << pov << ": " << line;
  }
  EXPECT_EQ(comments, 3) << "the exporter writes three comment lines";
  for (unsigned char c : text) {
    EXPECT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7F)) << "byte " << int(c) << " in " << pov;
  }
}

TEST(PovExport, SceneStringsNeverBecomeDirectives) {
  const fs::path dir = out_dir("injection");
  for (const std::string& text : sdl_injections(dir / "pwned.txt")) {
    const fs::path out = dir / "pov";
    fs::remove_all(out);
    PovExportOptions options;
    for (const PovrayJob& job : export_pov(hostile_scene(dir, text), out, options)) {
      expect_only_own_directives(job.pov);
    }
  }
}

TEST(PovExport, CommentTextKeepsPrintableAscii) {
  EXPECT_EQ(pov_comment_text("scene 'paper_fig1' (4-D), frame 7"),
            "scene 'paper_fig1' (4-D), frame 7");
  EXPECT_EQ(pov_comment_text("a\nb\rc\"d\\e\xc3\xa9"), "a?b?c?d?e??");
}

// Every regular file under `root`, with its size and modification time.
std::map<fs::path, std::pair<std::uintmax_t, fs::file_time_type>> files_under(
    const fs::path& root) {
  std::map<fs::path, std::pair<std::uintmax_t, fs::file_time_type>> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) out[e.path()] = {e.file_size(), e.last_write_time()};
  }
  return out;
}

TEST(PovExport, RenderWritesNothingOutsideTheOutputFolder) {
  // povray runs the .pov files: an injected #fopen … #write would run with it. The directives aim
  // at the folder above the output folder and at the output folder itself (povray's working
  // folder, which its own file-I/O security allows).
  const fs::path dir = out_dir("injection_render");
  const fs::path out = dir / "pov";
  fs::create_directories(out);
  const Scene scene = hostile_scene(
      dir, sdl_injections(dir / "pwned.txt")[0] + "\n" + sdl_injections("pwned.txt")[0]);
  const auto before = files_under(dir);
  PovExportOptions options;
  options.render = true;
  options.frames = FrameRange{0, 0};
  const std::vector<PovrayJob> jobs = export_pov(scene, out, options);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_TRUE(fs::is_regular_file(jobs[0].png));
  EXPECT_FALSE(fs::exists(dir / "pwned.txt"));
  EXPECT_FALSE(fs::exists(out / "pwned.txt"));
  for (const auto& [path, stamp] : files_under(dir)) {
    if (path.parent_path() == out) {
      EXPECT_TRUE(path == jobs[0].pov || path == jobs[0].png) << "unexpected file " << path;
    } else {
      EXPECT_TRUE(before.count(path) && before.at(path) == stamp) << "changed: " << path;
    }
  }
}

}  // namespace
}  // namespace ndr
