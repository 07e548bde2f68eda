// The SVG and PDF cross-check: the same frames drawn by ndrender's rasteriser and written as SVG
// and PDF (vector/vector_frame_writer.h), then rasterised by independent programs, rsvg-convert
// (librsvg) and pdftoppm (poppler), at the raster frame's size, must cover the same pixels.
//
// librsvg and poppler share nothing with the rasteriser: they stroke cairo's paths with their own
// scan converters, in sRGB-encoded values. Agreement checks that the vector frame holds the
// rasteriser's strokes (positions, widths, dots, trail dots, order and colours well enough to
// make the same ink) and that the document's size and units put them on the same pixels.
//
// Masks at half maximum (image_masks.h): a pixel is ink when it differs from the background by
// more than half the largest difference within kPeakRadius px, in each image's sRGB-encoded
// values: librsvg and poppler blend there, and the rasteriser anti-aliases its strokes' borders
// as they do (raster/stroke_tone.h). So every stroke is cut at half its coverage in both, faint or
// strong. Tolerance: IoU ≥ kMinVectorIou = 0.9. Measured on these frames: 0.916–0.986.
// What remains is the filters (the rasteriser's tent vs. the viewers' box coverage) and the vector
// frame's flat colour per edge. A one-pixel shift of a whole frame gives 0.46–0.69 (checked
// below, so the check can fail on a misplaced document). Not used here: the 8-cube, whose edges
// overlap so densely that precomposited opaque strokes (vector_frame_writer.h) and the
// rasteriser's translucent ones give masks of IoU 0.84–0.85 (measured at frame 30).
// On failure the masks stay in the test's output folder.
#include <gtest/gtest.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/vector/vector_frame_writer.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "image_masks.h"

namespace ndr {
namespace {
namespace fs = std::filesystem;

constexpr int kPeakRadius = 2;       // px: the strokes' cores are within 2 px of their borders
constexpr float kPeakFloor = 0.05f;  // of full scale: below, a pixel is background noise
constexpr double kMinVectorIou = 0.9;

struct VectorCase {
  std::string scene;  // relative to the source tree
  int frame;
  double image_scale;
};

// The mask shifted right by one pixel (what a half-pixel-per-side placement error would do).
test::Mask shifted(const test::Mask& m) {
  test::Mask out{m.width, m.height, std::vector<unsigned char>(m.on.size(), 0)};
  for (int y = 0; y < m.height; ++y) {
    for (int x = 1; x < m.width; ++x) {
      out.on[std::size_t(y) * m.width + x] = m.on[std::size_t(y) * m.width + x - 1];
    }
  }
  return out;
}

void run(const std::string& command) { ASSERT_EQ(std::system(command.c_str()), 0) << command; }

TEST(VectorCrossCheck, SvgAndPdfCoverTheRasterisersPixels) {
  const std::vector<VectorCase> cases{
      {"scenes/paper_fig1.json", 59, 0.5},
      {"tests/export/scenes/crosscheck_5cube_hue.json", 12, 1.0},
      {"tests/export/scenes/crosscheck_gaussian_ortho.json", 20, 1.0},
      {"scenes/cell24.json", 30, 0.5}};
  const fs::path out = fs::path(NDRENDER_BINARY_DIR) / "tests" / "export" / "out" / "vector";
  fs::remove_all(out);
  fs::create_directories(out);

  for (const VectorCase& c : cases) {
    Scene scene = load_scene(fs::path(NDRENDER_SOURCE_DIR) / c.scene);
    scene.image.width = static_cast<int>(scene.image.width * c.image_scale);
    scene.image.height = static_cast<int>(scene.image.height * c.image_scale);
    const FrameRenderer renderer(scene);
    FrameWorkspace workspace;
    Framebuffer framebuffer;
    renderer.render(c.frame, workspace, framebuffer);
    const fs::path dir = out / scene.name;
    fs::create_directories(dir);
    const fs::path raster = dir / "raster.png", svg = dir / "frame.svg", pdf = dir / "frame.pdf";
    write_frame(framebuffer, raster, {});
    write_vector_frame(renderer.items(), c.frame, workspace.list, svg, VectorFormat::kSvg);
    write_vector_frame(renderer.items(), c.frame, workspace.list, pdf, VectorFormat::kPdf);
    const std::string w = std::to_string(scene.image.width), h = std::to_string(scene.image.height);
    run(std::string(NDRENDER_RSVG_CONVERT) + " -w " + w + " -h " + h + " -o '" +
        (dir / "svg.png").string() + "' '" + svg.string() + "'");
    // pdftoppm names its output <root>.png with -singlefile.
    run(std::string(NDRENDER_PDFTOPPM) + " -png -singlefile -scale-to-x " + w + " -scale-to-y " +
        h + " '" + pdf.string() + "' '" + (dir / "pdf").string() + "'");

    const test::Image ours = test::read_image(raster);
    const Eigen::Vector3f bg = test::corner_colour(ours);  // the fit keeps a margin
    const test::Mask a = test::half_maximum_mask(ours, bg, kPeakRadius, kPeakFloor);
    EXPECT_GT(a.count(), 200u) << "the frame should show the object";
    for (const char* name : {"svg", "pdf"}) {
      const test::Image theirs = test::read_image(dir / (std::string(name) + ".png"));
      ASSERT_EQ(theirs.width, ours.width) << name;
      ASSERT_EQ(theirs.height, ours.height) << name;
      const test::Mask b =
          test::half_maximum_mask(theirs, test::corner_colour(theirs), kPeakRadius, kPeakFloor);
      const double iou = test::intersection_over_union(a, b);
      const double iou_shifted = test::intersection_over_union(a, shifted(b));
      std::printf(
          "[vector] %s frame %d %s: %dx%d, ink %zu px (raster) vs %zu px, IoU %.3f "
          "(shifted by 1 px: %.3f)\n",
          scene.name.c_str(), c.frame, name, ours.width, ours.height, a.count(), b.count(), iou,
          iou_shifted);
      EXPECT_GE(iou, kMinVectorIou) << scene.name << " " << name << ": masks in " << dir;
      EXPECT_LT(iou_shifted, kMinVectorIou) << "the check should see a one-pixel shift";
      if (iou < kMinVectorIou || std::getenv("NDRENDER_KEEP_MASKS")) {
        test::write_mask(a, dir / "mask_raster.png");
        test::write_mask(b, dir / (std::string("mask_") + name + ".png"));
      }
    }
  }
}

// The overlay's text and legends (overlay/overlay_layout.h) in the SVG and PDF cover the raster
// frame's text pixels: the labelled 4-cube at 480×360 with its strokes made invisible (opacity 0),
// so that the masks hold only glyphs, the axis glyph and the legend's swatch, and then with its
// strokes.
// Glyph stems at 10–14 px are about one pixel wide, and at half maximum such a stem falls on one
// pixel or its neighbour depending on each renderer's filter and blending space (the raster frame
// blends in linear light, which thickens light text on a dark background; librsvg and poppler
// blend in sRGB-encoded values): IoU measured 0.50–0.66 for the text alone, 0.80–0.86 with the
// strokes, though the glyphs sit on the same pixels. So this check allows one pixel: ink of one
// mask must lie within 1 px of ink of the other (both ways), for ≥ kMinNear = 0.95 of it —
// measured 0.998–1.000. A shift of 2 px of the whole frame gives 0.76–0.82 (checked below, so the
// check sees misplaced text).
constexpr double kMinNear = 0.95;

// The fraction of `a`'s ink within one pixel (8-neighbourhood) of `b`'s ink.
double near_fraction(const test::Mask& a, const test::Mask& b) {
  std::size_t ink = 0, near = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (!a.on[std::size_t(y) * a.width + x]) continue;
      ++ink;
      bool found = false;
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dx = -1; dx <= 1 && !found; ++dx) {
          const int u = x + dx, v = y + dy;
          found =
              u >= 0 && v >= 0 && u < b.width && v < b.height && b.on[std::size_t(v) * b.width + u];
        }
      near += found;
    }
  }
  return ink ? double(near) / double(ink) : 0.0;
}

TEST(VectorCrossCheck, OverlayTextCoversTheSamePixels) {
  const fs::path out = fs::path(NDRENDER_BINARY_DIR) / "tests" / "export" / "out" / "vector_text";
  fs::remove_all(out);
  fs::create_directories(out);
  for (const bool strokes : {false, true}) {
    Scene scene = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/labelled_4cube.json");
    scene.image.width = 480;
    scene.image.height = 360;
    if (!strokes)
      for (SceneObject& o : scene.objects) o.style.opacity = 0;
    const int frame = 30;
    const FrameRenderer renderer(scene);
    FrameWorkspace workspace;
    Framebuffer framebuffer;
    renderer.render(frame, workspace, framebuffer);
    const fs::path dir = out / (strokes ? "with_strokes" : "text_only");
    fs::create_directories(dir);
    const fs::path raster = dir / "raster.png", svg = dir / "frame.svg", pdf = dir / "frame.pdf";
    write_frame(framebuffer, raster, {});
    write_vector_frame(renderer.items(), frame, workspace.list, svg, VectorFormat::kSvg);
    write_vector_frame(renderer.items(), frame, workspace.list, pdf, VectorFormat::kPdf);
    run(std::string(NDRENDER_RSVG_CONVERT) + " -w 480 -h 360 -o '" + (dir / "svg.png").string() +
        "' '" + svg.string() + "'");
    run(std::string(NDRENDER_PDFTOPPM) + " -png -singlefile -scale-to-x 480 -scale-to-y 360 '" +
        pdf.string() + "' '" + (dir / "pdf").string() + "'");
    // The PDF holds the text as text: poppler's pdftotext (beside pdftoppm) reads the title back.
    const fs::path pdftotext = fs::path(NDRENDER_PDFTOPPM).parent_path() / "pdftotext";
    run("'" + pdftotext.string() + "' '" + pdf.string() + "' '" + (dir / "pdf.txt").string() + "'");
    {
      std::ifstream in(dir / "pdf.txt");
      const std::string words((std::istreambuf_iterator<char>(in)), {});
      EXPECT_NE(words.find("A 4-cube turning in the x₀x₃ and x₁x₂ planes"), std::string::npos)
          << words;
      EXPECT_NE(words.find("1111"), std::string::npos) << words;
    }
    const test::Image ours = test::to_linear(test::read_image(raster));
    const test::Mask a =
        test::half_maximum_mask(ours, test::corner_colour(ours), kPeakRadius, kPeakFloor);
    EXPECT_GT(a.count(), 1000u) << "the frame should show the overlay's text";
    for (const char* name : {"svg", "pdf"}) {
      const test::Image theirs = test::read_image(dir / (std::string(name) + ".png"));
      ASSERT_EQ(theirs.width, ours.width) << name;
      const test::Mask b =
          test::half_maximum_mask(theirs, test::corner_colour(theirs), kPeakRadius, kPeakFloor);
      const double iou = test::intersection_over_union(a, b);
      const double ab = near_fraction(a, b), ba = near_fraction(b, a);
      const test::Mask b2 = shifted(shifted(b));
      const double shifted_near = std::min(near_fraction(a, b2), near_fraction(b2, a));
      std::printf(
          "[vector text] %s %s: ink %zu px (raster) vs %zu px, IoU %.3f, within 1 px %.3f / %.3f "
          "(shifted by 2 px: %.3f)\n",
          strokes ? "with strokes" : "text only", name, a.count(), b.count(), iou, ab, ba,
          shifted_near);
      EXPECT_GE(ab, kMinNear) << name << ": masks in " << dir;
      EXPECT_GE(ba, kMinNear) << name << ": masks in " << dir;
      EXPECT_LT(shifted_near, kMinNear) << "the check should see a two-pixel shift";
      if (ab < kMinNear || ba < kMinNear || std::getenv("NDRENDER_KEEP_MASKS")) {
        test::write_mask(a, dir / "mask_raster.png");
        test::write_mask(b, dir / (std::string("mask_") + name + ".png"));
      }
    }
  }
}

}  // namespace
}  // namespace ndr
