// `ndrender export gltf SCENE -o FILE.glb|FILE.gltf [--frames A-B] [--max-keys N] [--step]
//                        [--edges lines|tubes|ribbons] [--edge-radius PX] [--faces]`
// `ndrender export html SCENE -o FILE.html [--frames A-B]`
// `ndrender export pov  SCENE [-o DIR] [--frames A-B] [--render] [--look flat|beauty] [--jobs N]
//                            [--width W] [--height H]`
//
// gltf: the animation as a glTF 2.0 mesh (LINES edges, or tubes/ribbons as TRIANGLES; POINTS
//       vertices and trail dots; with --faces the style's faces or cells as blended TRIANGLES;
//       COLOR_0 with the depth cue baked in, morph targets + a weights track, a camera node on
//       ndrender's last eye; export/gltf_exporter.h).
// html: one self-contained page that draws the frames with WebGL2 and turns the object in n-D
//       with the mouse (export/html_exporter.h).
// pov:  one POV-Ray scene per frame, DIR/frame_0000.pov …, whose camera performs ndrender's last
//       projection step and framing (export/pov_exporter.h); --render runs povray on them, in
//       parallel, into DIR/frame_0000.png …. Default DIR: out/<scene name>/pov.
// `ndrender export off SCENE -o FILE.off [--frame N] [--object NAME]`
// off:  one object's posed (and sliced) geometry at one frame, in world coordinates, as n-D OFF
//       (export/off_export.h); --object is needed when the scene has several objects.
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/cli/scene_warnings.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/export/gltf_exporter.h>
#include <ndrender/export/gltf_writer.h>
#include <ndrender/export/html_exporter.h>
#include <ndrender/export/off_export.h>
#include <ndrender/export/pov_exporter.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/scene/scene_loader.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace ndr::cli {
namespace {

namespace fs = std::filesystem;

struct GltfCommandOptions {
  std::string scene;
  std::string output;
  std::string frames;
  int max_keys = kDefaultGltfMaxKeys;
  bool step = false;
  std::string edges = "lines";
  double edge_radius = 0;
  bool faces = false;
};

struct HtmlCommandOptions {
  std::string scene;
  std::string output;
  std::string frames;
};

struct PovCommandOptions {
  std::string scene;
  std::string output;
  std::string frames;
  std::string look = "flat";
  bool render = false;
  int jobs = 0;
  int width = 0;  // 0: the scene's
  int height = 0;
};

struct OffCommandOptions {
  std::string scene;
  std::string output;
  int frame = 0;
  std::string object;
};

// The object named `name`, or the only one.
int off_object(const Scene& scene, const std::string& name) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!name.empty() && scene.objects[i].name == name) return static_cast<int>(i);
    names.push_back(std::string(1, '\'') + printable(scene.objects[i].name) + '\'');
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  if (name.empty() && scene.objects.size() == 1) return 0;
  if (name.empty())
    throw InputError("export off: the scene has " + std::to_string(scene.objects.size()) +
                     " objects; expected --object with one of " + list);
  throw InputError("--object: no object is named '" + printable(name) + "'; expected one of " +
                   list);
}

int run_off(const OffCommandOptions& o) {
  const Scene scene = load_scene(o.scene);
  print_scene_warnings(scene);
  if (o.frame >= scene.animation.frame_count)
    throw InputError("--frame: " + std::to_string(o.frame) +
                     " is beyond the animation; expected "
                     "a frame 0 … " +
                     std::to_string(scene.animation.frame_count - 1));
  const int object = off_object(scene, o.object);
  const WireMesh mesh = posed_geometry(scene, object, o.frame);
  export_off(scene, object, o.frame, o.output);
  std::printf("wrote %s: object '%s' at frame %d, %lld vertices, %zu edges, %zu faces in %d-D\n",
              o.output.c_str(), printable(scene.objects[object].name).c_str(), o.frame,
              static_cast<long long>(mesh.vertices.cols()), mesh.edges.size(), mesh.faces.size(),
              scene.dim);
  return 0;
}

int run_gltf(const GltfCommandOptions& o) {
  if (o.edge_radius > 0 && o.edges == "lines")
    throw InputError("--edge-radius: only for --edges tubes or ribbons (lines have no radius)");
  check_gltf_output_path(o.output);  // a bad path fails before the scene is even read
  const Scene scene = load_scene(o.scene);
  print_scene_warnings(scene);
  GltfExportOptions options;
  if (!o.frames.empty())
    options.frames = parse_frame_range(o.frames, scene.animation.frame_count, "--frames");
  options.max_keys = o.max_keys;
  options.interpolation = o.step ? KeyInterpolation::kStep : KeyInterpolation::kLinear;
  options.edges = o.edges == "tubes"     ? GltfEdges::kTubes
                  : o.edges == "ribbons" ? GltfEdges::kRibbons
                                         : GltfEdges::kLines;
  options.edge_radius_px = o.edge_radius;
  options.faces = o.faces;
  export_gltf(scene, o.output, options);
  const int frames = options.frames ? options.frames->last - options.frames->first + 1
                                    : scene.animation.frame_count;
  const int keys =
      static_cast<int>(gltf_key_frames(0, std::max(0, frames - 1), options.max_keys).size());
  std::printf("wrote %s: %zu objects, %d frames as %d keys (%d morph targets), %s\n",
              shown(o.output).c_str(), scene.objects.size(), frames, keys, keys - 1,
              o.step ? "STEP" : "LINEAR");
  return 0;
}

int run_html(const HtmlCommandOptions& o) {
  const Scene scene = load_scene(o.scene);
  print_scene_warnings(scene);
  ViewerOptions options;
  if (!o.frames.empty())
    options.frames = parse_frame_range(o.frames, scene.animation.frame_count, "--frames");
  const std::string page = viewer_html(scene, options);
  write_file_atomically(o.output, page);
  const int first = options.frames ? options.frames->first : 0;
  const int last = options.frames ? options.frames->last : scene.animation.frame_count - 1;
  std::printf("wrote %s: %zu objects, frames %d-%d, %zu bytes\n", o.output.c_str(),
              scene.objects.size(), first, last, page.size());
  return 0;
}

int run_pov(const PovCommandOptions& o) {
  Scene scene = load_scene(o.scene);
  print_scene_warnings(scene);
  // Like `render --width/--height`: the framing then fits the new size.
  if (o.width > 0) scene.image.width = o.width;
  if (o.height > 0) scene.image.height = o.height;
  const fs::path dir = output_folder_or_default(o.output, scene.name, "pov");
  PovExportOptions options;
  if (!o.frames.empty())
    options.frames = parse_frame_range(o.frames, scene.animation.frame_count, "--frames");
  options.look = o.look == "beauty" ? PovLook::kBeauty : PovLook::kFlat;
  options.render = o.render;
  options.parallel = o.jobs;
  const auto jobs = export_pov(scene, dir, options);
  std::printf("wrote %zu POV-Ray frames to %s%s\n", jobs.size(), shown(dir.string()).c_str(),
              o.render ? " and rendered them to PNG" : "");
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app, CommandResult& result) {
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export the animation for other tools: glTF (three.js, Blender), an HTML viewer, POV-Ray, or "
      "one frame's geometry as OFF");
  cmd->require_subcommand(1);

  auto g = std::make_shared<GltfCommandOptions>();
  CLI::App* gltf = cmd->add_subcommand(
      "gltf", "Animated glTF 2.0 line mesh (.glb or .gltf): the projection stopped at 3-D");
  gltf->add_option("scene", g->scene, "Scene file (JSON)")->required();
  gltf->add_option("-o,--output", g->output,
                   "Output file, .glb (binary) or .gltf (JSON, buffer embedded)")
      ->required();
  gltf->add_option("--frames", g->frames, "Only frames A-B (inclusive), A- (to the end) or A");
  add_integer_option(*gltf, "--max-keys", g->max_keys,
                     "At most this many keyed frames (morph targets + 1); longer animations are "
                     "sampled evenly",
                     {2, kMaxGltfMaxKeys});
  gltf->add_flag(
      "--step", g->step,
      "STEP interpolation: hold each keyed frame (default LINEAR: cross-fade between keys)");
  gltf->add_option("--edges", g->edges,
                   "lines: glTF LINES (1 px in WebGL, not rendered by Blender); tubes or ribbons: "
                   "triangles as wide as the picture's strokes")
      ->check(CLI::IsMember({"lines", "tubes", "ribbons"}))
      ->capture_default_str();
  add_real_option(*gltf, "--edge-radius", g->edge_radius,
                  "Radius of tubes and ribbons in pixels of the scene's picture (default: half "
                  "the style's edge width)",
                  {0.0, 1000.0, true})
      ->default_str("");
  gltf->add_flag("--faces", g->faces,
                 "Add the faces (or shrunk, coloured cells) the style draws, as alpha-blended "
                 "TRIANGLES");
  gltf->callback([g, &result] { result.exit_code = run_gltf(*g); });

  auto h = std::make_shared<HtmlCommandOptions>();
  CLI::App* html = cmd->add_subcommand(
      "html", "One self-contained web page (WebGL2, offline): play the frames, turn in n-D");
  html->add_option("scene", h->scene, "Scene file (JSON)")->required();
  html->add_option("-o,--output", h->output, "Output file (.html)")->required();
  html->add_option("--frames", h->frames, "Only frames A-B (inclusive), A- (to the end) or A");
  html->callback([h, &result] { result.exit_code = run_html(*h); });

  auto p = std::make_shared<PovCommandOptions>();
  CLI::App* pov = cmd->add_subcommand(
      "pov", "One POV-Ray scene per frame, with ndrender's camera; --render makes PNGs");
  pov->add_option("scene", p->scene, "Scene file (JSON)")->required();
  pov->add_option("-o,--output", p->output, "Output folder (default: out/<scene name>/pov)");
  pov->add_option("--frames", p->frames, "Only frames A-B (inclusive), A- (to the end) or A");
  pov->add_flag("--render", p->render,
                "Render the frames with povray (headless, in parallel) into PNGs beside them");
  pov->add_option("--look", p->look,
                  "flat: unlit colours, the rasteriser's look; beauty: lit and shaded")
      ->check(CLI::IsMember({"flat", "beauty"}))
      ->capture_default_str();
  add_image_size_options(*pov, p->width, p->height);
  add_integer_option(*pov, "--jobs", p->jobs, "povray processes at once (default: one per core)",
                     {1, 256})
      ->default_str("");
  pov->callback([p, &result] { result.exit_code = run_pov(*p); });

  auto f = std::make_shared<OffCommandOptions>();
  CLI::App* off = cmd->add_subcommand(
      "off", "One object's posed (and sliced) geometry at one frame as n-D OFF");
  off->add_option("scene", f->scene, "Scene file (JSON)")->required();
  off->add_option("-o,--output", f->output, "Output file (.off)")->required();
  add_integer_option(*off, "--frame", f->frame, "The frame (default 0)", {0, kMaxFrames - 1})
      ->default_str("0");
  off->add_option("--object", f->object, "The object, by name (needed when the scene has several)");
  off->callback([f, &result] { result.exit_code = run_off(*f); });
}

}  // namespace ndr::cli
