// cairo_frames SCENE --frames A-B -o DIR [--width W] [--height H]: the cairo baseline of
// tests/bench/throughput_vs_cairo.sh. As one process it does what
// `ndrender render SCENE --frames A-B -o DIR --threads 1` does, with cairo (Debian's libcairo) as
// the rasteriser: it loads the scene with the project's loader (load_scene), projects each frame
// through the project's FrameRenderer (pose, view, projection chain, the animation's framing,
// depth sort: tests/bench/cairo_strokes.h), strokes the segments with cairo (round caps, one
// cairo_stroke() per segment, one cairo_arc() + cairo_fill() per dot, as bench_render does) and
// writes each frame with cairo_surface_write_to_png to DIR/frame_NNNN.png (frame_path, the names
// ndrender gives them). Same size, same frames, one thread.
//
// Fairness, what each side does:
//   - both processes start, load and check the scene, and build the FrameRenderer (chain,
//     framing) the same way; both project each frame with the same code on one core (ndrender
//     with --threads 1; the script also times it on every core, as a second line);
//   - ndrender rasterises in float linear light, premultiplied, with an analytic coverage profile
//     per stroke, interpolates the depth cue along each edge, and quantises to 8-bit sRGB for its
//     own PNG writer (its line-art deflate encoder, no row filters; only the pixels a stroke may
//     have touched are quantised, the rest are the background's); it also writes its manifest
//     (ndrender.json) and writes each frame atomically (a temporary file, then a rename);
//   - cairo is handed the finished pixel segments, one sRGB colour each, and blends in 8-bit
//     sRGB on an RGB24 surface (no alpha, as ndrender's opaque frames have none); its PNG writer
//     is libpng's (cairo's defaults: zlib's default level, adaptive row filters), writing in place;
//   - text overlays and faces are not drawn by this baseline: the benchmark scenes have none.
// Errors are the project's: a bad scene or argument exits 2, an unwritable frame exits 3.
#include <cairo.h>
#include <ndrender/core/error.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_loader.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cairo_strokes.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

struct Arguments {
  fs::path scene;
  std::string frames;  // empty: every frame
  fs::path output;
  int width = 0;   // 0: the scene's
  int height = 0;  // 0: the scene's
};

int positive(const char* text, const char* option) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v <= 0 || v > 1 << 20)
    throw InputError(std::string(option) + ": expected a positive integer, got " + printable(text));
  return static_cast<int>(v);
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--frames" && has_value) {
      a.frames = argv[++i];
    } else if (arg == "-o" && has_value) {
      a.output = argv[++i];
    } else if (arg == "--width" && has_value) {
      a.width = positive(argv[++i], "--width");
    } else if (arg == "--height" && has_value) {
      a.height = positive(argv[++i], "--height");
    } else if (a.scene.empty() && !arg.empty() && arg[0] != '-') {
      a.scene = arg;
    } else {
      throw InputError(
          "unexpected argument " + printable(arg) +
          "; usage: cairo_frames SCENE [--frames A-B] -o DIR [--width W] [--height H]");
    }
  }
  if (a.scene.empty() || a.output.empty())
    throw InputError("usage: cairo_frames SCENE [--frames A-B] -o DIR [--width W] [--height H]");
  return a;
}

void run(const Arguments& a) {
  Scene scene = load_scene(a.scene);
  // As `render --width/--height`: the framing then fits the new size.
  if (a.width > 0) scene.image.width = a.width;
  if (a.height > 0) scene.image.height = a.height;
  check_image_size(scene.image.width, scene.image.height, "--width/--height");
  const int frame_count = scene.animation.frame_count;
  std::optional<FrameRange> range;
  if (!a.frames.empty()) range = parse_frame_range(a.frames, frame_count, "--frames");
  const std::vector<int> frames = select_frames(frame_count, range, std::nullopt);

  std::error_code ec;
  fs::create_directories(a.output, ec);
  if (ec) throw OutputError(a.output.string(), "cannot create the folder: " + ec.message());

  const FrameRenderer renderer(scene);  // chain and framing: fixed for the whole animation
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, scene.image.width, scene.image.height);
  cairo_t* cr = cairo_create(surface);
  for (int frame : frames) {
    bench::cairo_draw(cr, scene, bench::cairo_strokes(renderer, frame));
    cairo_surface_flush(surface);
    const std::string path = frame_path(a.output, frame, frame_count, "png").string();
    if (cairo_surface_write_to_png(surface, path.c_str()) != CAIRO_STATUS_SUCCESS) {
      cairo_destroy(cr);
      cairo_surface_destroy(surface);
      throw OutputError(path, "cairo_surface_write_to_png failed");
    }
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
}

}  // namespace
}  // namespace ndr

int main(int argc, char** argv) {
  try {
    ndr::run(ndr::parse(argc, argv));
    return 0;
  } catch (const ndr::Error& e) {
    std::fprintf(stderr, "cairo_frames: error: %s\n", e.what());
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cairo_frames: internal error: %s\n", e.what());
    return static_cast<int>(ndr::ExitCode::kInternal);
  }
}
