// LaTeX in overlay text (overlay/latex_typesetter.h) and font families (overlay/text_font.h): a
// typeset label lands where the layout puts it in PNG, SVG and PDF, the SVG holds its outlines as
// paths, the disk cache is used (and a corrupt entry ignored), the strict SVG reader refuses what
// dvisvgm does not write, and another family draws other glyphs. Errors as one line: tests/cli/
// latex.cmake. Every test uses a cache folder of its own (NDRENDER_CACHE_DIR).
#include <gtest/gtest.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/overlay/latex_cache.h>
#include <ndrender/overlay/latex_paths.h>
#include <ndrender/overlay/latex_typesetter.h>
#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/overlay/overlay_prepare.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>
#include <ndrender/vector/vector_frame_writer.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "image_masks.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "latex" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  ::setenv("NDRENDER_CACHE_DIR", (dir / "cache").c_str(), 1);
  return dir;
}

// A white 200 × 150 frame whose 4-cube is invisible (opacity 0): only the overlay makes ink.
Scene label_scene(const std::string& label, const std::string& overlay = "") {
  const std::string text = R"({"dim": 4, "image": {"width": 200, "height": 150,
    "background": "#ffffff"}, )" +
                           overlay + R"( "objects": [{"shape": "hypercube",
    "style": {"opacity": 0}, "labels": [{"vertex": 0, "text": ")" +
                           label + R"("}]}]})";
  return build_scene(parse_scene(text, "latex_test.json"));
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t occurrences(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

void run(const std::string& command) { ASSERT_EQ(std::system(command.c_str()), 0) << command; }

struct InkBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  std::size_t count = 0;
};
// Pixels darker than the white background by more than a quarter, in the image's blending space
// (give the raster frame through to_linear: it blends in linear light, the viewers in sRGB
// values), so coverage above a quarter in each: the glyphs' cores, not their faint fringes.
InkBox ink_box(const test::Image& im) {
  InkBox b;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      if (im.at(x, y, 0) > 0.75f) continue;
      ++b.count;
      b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
      b.x1 = std::max(b.x1, x + 1), b.y1 = std::max(b.y1, y + 1);
    }
  return b;
}

// Writes the frame as PNG, SVG and PDF and rasterises the vector files at the frame's size.
void write_all(const Scene& scene, const fs::path& dir) {
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  Framebuffer framebuffer;
  renderer.render(0, workspace, framebuffer);
  write_frame(framebuffer, dir / "frame.png", {});
  write_vector_frame(renderer.items(), 0, workspace.list, dir / "frame.svg", VectorFormat::kSvg);
  write_vector_frame(renderer.items(), 0, workspace.list, dir / "frame.pdf", VectorFormat::kPdf);
  const std::string w = std::to_string(scene.image.width), h = std::to_string(scene.image.height);
  run(std::string(NDRENDER_RSVG_CONVERT) + " -w " + w + " -h " + h + " -o '" +
      (dir / "svg.png").string() + "' '" + (dir / "frame.svg").string() + "'");
  run(std::string(NDRENDER_PDFTOPPM) + " -png -singlefile -scale-to-x " + w + " -scale-to-y " + h +
      " '" + (dir / "frame.pdf").string() + "' '" + (dir / "pdf").string() + "'");
}

constexpr const char* kFraction = R"($\\frac{1}{\\sqrt{2}}(e_1+e_2)$)";

TEST(Latex, LabelLandsAtItsAnchorInPngSvgAndPdf) {
  const fs::path dir = test_dir("anchor");
  // Labels 0.85 × 24 px, at their anchor (fixed: no leader line, whose ink is not the label's).
  const std::string big = R"("overlay": {"font_size": 24, "label_placement": "fixed"},)";
  const Scene scene = label_scene(kFraction, big);
  write_all(scene, dir);
  // Where the layout put the outlines: the mark's ink bounds in pixels.
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  renderer.project(0, workspace);
  const std::vector<OverlayMark> marks = overlay_marks(workspace.list, 0);
  const OverlayMark* mark = nullptr;
  for (const OverlayMark& m : marks)
    if (m.kind == OverlayMark::kLatex) mark = &m;
  ASSERT_NE(mark, nullptr);
  const double k = mark->size / 10;
  const LatexPaths& p = *mark->latex;
  // The baseline: the fraction's parentheses and root reach the top and bottom of TeX's box, so
  // the outlines' bounds (from dvisvgm's page) meet the box the log states (0.3 pt: dvisvgm's
  // bounding box is exact to its 6 decimals, the log to TeX's 5).
  EXPECT_NEAR(p.ink_y0, -p.height, 0.3);
  EXPECT_NEAR(p.ink_y1, p.depth, 0.3);
  EXPECT_GT(p.width, 40);  // pt: the fraction and (e_1 + e_2)
  const double x0 = mark->x + k * p.ink_x0, x1 = mark->x + k * p.ink_x1;
  const double y0 = mark->y + k * p.ink_y0, y1 = mark->y + k * p.ink_y1;
  // An empty label draws nothing.
  const fs::path empty_dir = dir / "empty";
  fs::create_directories(empty_dir);
  write_all(label_scene("", big), empty_dir);
  for (const std::string name : {"frame", "svg", "pdf"}) {
    const auto read = [&](const fs::path& d) {
      const test::Image im = test::read_image(d / (name + ".png"));
      return name == "frame" ? test::to_linear(im) : im;
    };
    const InkBox b = ink_box(read(dir)), none = ink_box(read(empty_dir));
    EXPECT_GT(b.count, 60u) << name;
    EXPECT_EQ(none.count, 0u) << name;
    // Within 1 px of the layout's box: the core threshold keeps the ink inside the outlines'
    // bounds, and a stem or bar reaching a bound covers its pixel by more than a quarter.
    EXPECT_NEAR(b.x0, x0, 1.0) << name;
    EXPECT_NEAR(b.x1, x1, 1.0) << name;
    EXPECT_NEAR(b.y0, y0, 1.0) << name;
    EXPECT_NEAR(b.y1, y1, 1.0) << name;
  }
  const std::string svg = read_file(dir / "frame.svg");
  EXPECT_GT(occurrences(svg, "<path"), occurrences(read_file(empty_dir / "frame.svg"), "<path"));
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("<text"), std::string::npos);
}

TEST(Latex, DiskCacheIsUsedAndACorruptEntryRetypeset) {
  const fs::path dir = test_dir("cache");
  // A text no earlier run has typeset: the pid in it.
  const std::string text = "$x_{" + std::to_string(::getpid()) + "}$";
  const Scene scene = label_scene(text);
  const int before = latex_runs();
  prepare_overlay(scene);
  EXPECT_EQ(latex_runs(), before + 1);
  prepare_overlay(scene);  // from memory
  forget_typeset_texts();
  prepare_overlay(scene);  // from the disk cache
  EXPECT_EQ(latex_runs(), before + 1);
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(latex_cache_folder())) entries.push_back(e.path());
  ASSERT_EQ(entries.size(), 1u);
  const std::string entry = read_file(entries[0]);
  std::ofstream(entries[0], std::ios::trunc) << entry.substr(0, entry.size() / 2);
  forget_typeset_texts();
  prepare_overlay(scene);  // the cut entry is ignored, typeset again and rewritten
  EXPECT_EQ(latex_runs(), before + 2);
  EXPECT_EQ(read_file(entries[0]), entry);
}

TEST(Latex, AllTextsOfASceneAreOneRun) {
  test_dir("one_run");
  const std::string pid = std::to_string(::getpid());
  const std::string json = R"({"dim": 4, "image": {"width": 200, "height": 150},
    "overlay": {"title": "$a_{)" +
                           pid + R"(}$", "counter": {"format": "$t = {time}$"}},
    "animation": {"frames": 3}, "objects": [{"shape": "hypercube",
    "labels": [{"vertex": 0, "text": "$b_{)" +
                           pid + R"(}$"}, {"vertex": 1, "text": "$c$"}]}]})";
  const Scene scene = build_scene(parse_scene(json, "latex_test.json"));
  const int before = latex_runs();
  const FrameRenderer renderer(scene);  // prepares the overlay: title, labels, 3 counters
  FrameWorkspace workspace;
  Framebuffer framebuffer;
  for (int f = 0; f < 3; ++f) renderer.render(f, workspace, framebuffer);
  EXPECT_EQ(latex_runs(), before + 1);
}

TEST(Latex, DollarsArePlainTextWhenLatexIsOffOrEscaped) {
  test_dir("plain");
  for (const auto& [label, overlay] :
       {std::pair<std::string, std::string>{"costs $5 or $6", R"("overlay": {"latex": false},)"},
        {R"(costs \\$5)", ""}}) {
    const Scene scene = label_scene(label, overlay);
    EXPECT_TRUE(scene.overlay.latex_texts.empty());
    const FrameRenderer renderer(scene);
    FrameWorkspace workspace;
    renderer.project(0, workspace);
    const std::vector<OverlayMark> marks = overlay_marks(workspace.list, 0);
    ASSERT_FALSE(marks.empty());
    EXPECT_EQ(marks.back().kind, OverlayMark::kText);
    EXPECT_NE(marks.back().text.find("$5"), std::string::npos) << marks.back().text;
    EXPECT_EQ(marks.back().text.find('\\'), std::string::npos) << marks.back().text;
  }
}

TEST(LatexSvg, TheReaderTakesDvisvgmsTextAndRefusesTheRest) {
  const std::string head =
      "<?xml version='1.0'?><!-- dvisvgm --><svg xmlns='http://www.w3.org/2000/svg' "
      "xmlns:xlink='http://www.w3.org/1999/xlink'><defs><path id='g1' d='M0 0L1 0L1-1Z'/></defs>"
      "<g id='page1'>";
  const auto parse = [&](const std::string& body) {
    return parse_latex_svg(head + body + "</g></svg>", 2, 1, 0);
  };
  const auto ok = parse(
      "<use x='1' y='2' xlink:href='#g1'/><rect x='0' y='0' width='2' "
      "height='.5'/>");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->verbs.size(), 4u + 5u);
  // y in pt from the baseline: 72.27/72 · bp − height (1 pt).
  EXPECT_NEAR(ok->points[1], 2 * 72.27 / 72 - 1, 1e-12);
  EXPECT_FALSE(parse("<script>alert(1)</script>"));
  EXPECT_FALSE(parse("<image xlink:href='file:///etc/passwd'/>"));
  EXPECT_FALSE(parse("<use x='0' y='0' xlink:href='#nowhere'/>"));
  EXPECT_FALSE(parse("<g transform='scale(2)'></g>"));
  EXPECT_FALSE(parse("<path d='M0 0A1 1 0 0 1 2 2'/>"));
  EXPECT_FALSE(parse("<path d='M0 0Z 3 4'/>"));
  EXPECT_FALSE(parse("<path d='M0 0L1e999 0'/>"));
  EXPECT_FALSE(parse("text between elements"));
  EXPECT_FALSE(parse_latex_svg(std::string(kMaxSvgBytes + 1, ' '), 0, 0, 0));
}

TEST(Font, AnotherFamilyDrawsOtherGlyphsAndThePdfNamesIt) {
  const fs::path dir = test_dir("font");
  const std::string title = R"("title": {"text": "Tesseract", "anchor": "top-left"})";
  const Scene sans = label_scene("", R"("overlay": {)" + title + "},");
  const Scene serif = label_scene("", R"("overlay": {"font": "DejaVu Serif", )" + title + "},");
  const Scene same = label_scene("", R"("overlay": {"font": "dejavu sans", )" + title + "},");
  const auto ink = [&](const Scene& s, const std::string& name) {
    fs::create_directories(dir / name);
    write_all(s, dir / name);
    return ink_box(test::read_image(dir / name / "frame.png"));
  };
  const InkBox a = ink(sans, "sans"), b = ink(serif, "serif"), c = ink(same, "same");
  EXPECT_GT(a.count, 50u);
  EXPECT_EQ(c.count, a.count);  // fontconfig's DejaVu Sans is the default's file
  EXPECT_NE(b.count, a.count);
  EXPECT_NE(b.x1, a.x1);  // other advances
  EXPECT_NE(read_file(dir / "serif" / "frame.pdf").find("DejaVuSerif"), std::string::npos);
  EXPECT_EQ(read_file(dir / "sans" / "frame.pdf").find("DejaVuSerif"), std::string::npos);
  EXPECT_GT(ink_box(test::read_image(dir / "serif" / "svg.png")).count, 50u);
}

}  // namespace
}  // namespace ndr
