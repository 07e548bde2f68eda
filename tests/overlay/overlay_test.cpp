// The overlay (scene/overlay.h, overlay/overlay_layout.h): text and legends land where the layout
// puts them, in raster frames and in SVG and PDF, and a scene without an overlay draws exactly
// what it drew before. The raster-vs-vector agreement of the ink is checked with the other
// vector cross-checks (tests/export/vector_crosscheck_test.cpp); bad text is in tests/scene/bad.
#include <gtest/gtest.h>
#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/overlay_text.h>
#include <ndrender/scene/pixel_scale.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>
#include <ndrender/vector/vector_frame_writer.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "render/test_scenes.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

Scene scene_from(const std::string& overlay, const std::string& object_extra = "") {
  const std::string text = R"({"dim": 4, "image": {"width": 320, "height": 240},
    "camera": {"margin": 0.2},)" +
                           overlay +
                           R"( "objects": [{"name": "cube", "shape": "hypercube", "keys":
                           [{"frame": 0, "rotations": [[0, 3, 20], [1, 2, 15]]}])" +
                           object_extra + "}]}";
  return build_scene(parse_scene(text, "overlay_test.json"));
}

using test::render;

// The box of the pixels where a and b differ by more than 1/255 in some channel, and how many.
struct Difference {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  int count = 0;
};
Difference difference(const Framebuffer& a, const Framebuffer& b) {
  Difference d;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const float* p = a.pixel(x, y);
      const float* q = b.pixel(x, y);
      bool differs = false;
      for (int c = 0; c < 4; ++c) differs |= std::abs(p[c] - q[c]) > 1.0f / 255;
      if (!differs) continue;
      ++d.count;
      d.x0 = std::min(d.x0, x);
      d.y0 = std::min(d.y0, y);
      d.x1 = std::max(d.x1, x);
      d.y1 = std::max(d.y1, y);
    }
  }
  return d;
}

TEST(Overlay, IsOffUnlessAsked) {
  const Scene plain = scene_from("");
  EXPECT_FALSE(plain.has_overlay());
  const Scene empty = scene_from(R"("overlay": {"title": false, "legend": false},)");
  EXPECT_FALSE(empty.has_overlay());
  EXPECT_EQ(difference(render(plain, 0), render(empty, 0)).count, 0);
}

TEST(Overlay, TitleInkIsInItsBox) {
  // Font 12 px, margin 10 px, the title (1.3 × 12 = 15.6 px) at the top-left: its ink lies in
  // x ∈ [10, 10 + advance], y ∈ [10, 10 + ascent + descent] (DejaVu Sans: 1.16 em), give or take
  // the anti-aliasing's pixel.
  const Scene plain = scene_from("");
  const Scene titled = scene_from(
      R"("overlay": {"font_size": 12, "margin": 10, "title": {"text": "Hello", "anchor": "top-left"}},)");
  const Difference d = difference(render(plain, 0), render(titled, 0));
  ASSERT_GT(d.count, 60) << "the title should put ink in the frame";
  EXPECT_GE(d.x0, 9);
  EXPECT_LE(d.x0, 13);
  EXPECT_GE(d.y0, 9);
  EXPECT_LE(d.y1, 10 + std::ceil(1.17 * 15.6) + 1);
  // "Hello" at 15.6 px is about 2.9 em × 0.6… wide: between 30 and 50 px.
  EXPECT_GT(d.x1 - d.x0, 30);
  EXPECT_LT(d.x1 - d.x0, 50);
}

TEST(Overlay, AnchorsPlaceItemsInTheirCorner) {
  const Scene plain = scene_from("");
  const Framebuffer base = render(plain, 0);
  struct Case {
    const char* anchor;
    bool right, bottom;
  };
  for (const Case c : {Case{"top-left", false, false}, Case{"top-right", true, false},
                       Case{"bottom-left", false, true}, Case{"bottom-right", true, true}}) {
    const Scene s = scene_from(R"("overlay": {"margin": 6, "counter": {"anchor": ")" +
                               std::string(c.anchor) + R"(", "format": "frame {frame}"}},)");
    const Difference d = difference(base, render(s, 0));
    ASSERT_GT(d.count, 30) << c.anchor;
    if (c.right) {
      EXPECT_GE(d.x1, 320 - 6 - 3) << c.anchor;
      EXPECT_LE(d.x1, 320 - 6 + 1) << c.anchor;
      EXPECT_GT(d.x0, 200) << c.anchor;
    } else {
      EXPECT_LE(d.x0, 6 + 3) << c.anchor;
      EXPECT_GE(d.x0, 5) << c.anchor;
      EXPECT_LT(d.x1, 120) << c.anchor;
    }
    if (c.bottom) {
      EXPECT_LE(d.y1, 240 - 6) << c.anchor;
      EXPECT_GT(d.y0, 200) << c.anchor;
    } else {
      EXPECT_GE(d.y0, 5) << c.anchor;
      EXPECT_LT(d.y1, 40) << c.anchor;
    }
  }
}

TEST(Overlay, CounterFollowsTheFrame) {
  const Scene s = scene_from(
      R"("animation": {"frames": 20}, "overlay": {"counter": {"format": "{frame}/{frames} {{t}} {time}"}},)");
  const FrameRenderer renderer(s);
  FrameWorkspace workspace;
  renderer.project(7, workspace);
  const auto marks = overlay_marks(workspace.list, 7);
  ASSERT_EQ(marks.size(), 1u);
  EXPECT_EQ(marks[0].text, "7/20 {t} 0.23");  // 7 / 30 fps
}

TEST(Overlay, LabelsFollowTheirVertex) {
  // Fixed placement: up and right of the dot (automatic placement is label_placement_test.cpp's).
  const Scene s = scene_from(R"("overlay": {"font_size": 12, "label_placement": "fixed"},)",
                             R"(, "labels": [{"vertex": 5, "text": "V5"}])");
  const FrameRenderer renderer(s);
  for (const int frame : {0}) {
    FrameWorkspace workspace;
    renderer.project(frame, workspace);
    const PixelVertex& v = workspace.list.geometry.vertices(0)[5];
    ASSERT_TRUE(v.visible);
    const auto marks = overlay_marks(workspace.list, frame);
    ASSERT_EQ(marks.size(), 2u);  // the halo, then the text
    EXPECT_EQ(marks[0].kind, OverlayMark::kTextHalo);
    EXPECT_EQ(marks[1].text, "V5");
    // Up and right of the dot (radius 2.5 px): the baseline's origin within 2 … 6 px of it.
    EXPECT_GT(marks[1].x, v.point.x + 2);
    EXPECT_LT(marks[1].x, v.point.x + 6);
    EXPECT_LT(marks[1].y, v.point.y - 2);
    EXPECT_GT(marks[1].y, v.point.y - 6);
  }
  // The ink: right of and above the vertex, within a label's box (2 glyphs of 10.2 px).
  Scene plain = s;
  plain.objects[0].labels.clear();
  FrameWorkspace workspace;
  renderer.project(0, workspace);
  const PixelVertex& v = workspace.list.geometry.vertices(0)[5];
  const Difference d = difference(render(plain, 0), render(s, 0));
  ASSERT_GT(d.count, 20);
  EXPECT_GE(d.x0, v.point.x - 1);
  EXPECT_LE(d.x1, v.point.x + 30);
  EXPECT_GE(d.y0, v.point.y - 20);
  EXPECT_LE(d.y1, v.point.y + 1);
}

// A label's halo (the background colour around its text) hides edges, never trail dots or other
// labels' text. A red trail of vertex 5 ends under label A, centred on the dot; label B, moved
// onto A with an offset, overlaps A's text with its halo. Every pixel that is trail ink (red) with
// no labels, or A's text ink with A alone, must still be ink (far from the white background)
// with both labels: a halo drawn over it would make it white. Each check covers at least 20 such
// pixels inside a halo's box, so it sees an erasing halo.
TEST(Overlay, HalosNeverEraseTrailDotsOrOtherLabels) {
  const std::string labels_a = R"({"vertex": 5, "text": "AAAA", "anchor": "center"})";
  const std::string labels_b = R"({"vertex": 5, "text": "BBBB", "offset": [-14, 7]})";
  const auto scene_with = [](const std::string& labels) {
    const std::string text = R"({"dim": 4, "animation": {"frames": 30},
      "image": {"width": 320, "height": 240, "background": "#ffffff"},
      "overlay": {"font_size": 14}, "camera": {"margin": 0.2},
      "objects": [{"shape": "hypercube", "style": {"depth_cue": "none"},
        "trails": [{"vertices": [5], "color": "#ff0000", "dot_radius": 3}],
        "labels": [)" + labels +
                             R"(],
        "keys": [{"frame": 0, "rotations": [[0, 3, 20], [1, 2, 15]]},
                 {"frame": 29, "rotations": [[0, 3, 50], [1, 2, 35]]}]}]})";
    return build_scene(parse_scene(text, "halo_test.json"));
  };
  const int frame = 29;
  const Framebuffer none = render(scene_with(""), frame);
  const Framebuffer only_a = render(scene_with(labels_a), frame);
  const Scene both_scene = scene_with(labels_a + ", " + labels_b);
  const Framebuffer both = render(both_scene, frame);
  // The halos' boxes with both labels.
  const FrameRenderer renderer(both_scene);
  FrameWorkspace workspace;
  renderer.project(frame, workspace);
  std::vector<PixelRect> halos;
  for (const OverlayMark& m : overlay_marks(workspace.list, frame))
    if (m.kind == OverlayMark::kTextHalo) halos.push_back(m.box);
  ASSERT_EQ(halos.size(), 2u);
  const auto in_halo = [&](int x, int y) {
    return std::any_of(halos.begin(), halos.end(), [&](const PixelRect& b) {
      return x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
    });
  };
  // Ink: a channel more than 0.3 from the white background (linear values).
  const auto ink = [](const float* p) { return std::min({p[0], p[1], p[2]}) < 0.7f; };
  const auto red = [](const float* p) { return p[0] - p[1] > 0.4f && p[0] - p[2] > 0.4f; };
  const auto dark = [](const float* p) { return std::max({p[0], p[1], p[2]}) < 0.3f; };
  int trail_checked = 0, text_checked = 0;
  for (int y = 0; y < both.height(); ++y) {
    for (int x = 0; x < both.width(); ++x) {
      if (!in_halo(x, y)) continue;
      if (red(none.pixel(x, y))) {
        ++trail_checked;
        EXPECT_TRUE(ink(both.pixel(x, y))) << "trail dot erased at (" << x << ", " << y << ")";
      }
      // A's text: dark with A alone where it was not without labels.
      if (dark(only_a.pixel(x, y)) && !dark(none.pixel(x, y))) {
        ++text_checked;
        EXPECT_TRUE(ink(both.pixel(x, y))) << "label A erased at (" << x << ", " << y << ")";
      }
    }
  }
  EXPECT_GE(trail_checked, 20) << "the trail should run under a halo";
  EXPECT_GE(text_checked, 20) << "label A's text should lie under B's halo";
}

TEST(Overlay, AxisGlyphFollowsTheObjectsAxes) {
  // No rotation: x₀ projects to the right, x₁ up; x₂ and x₃ (removed axes) to nothing at the
  // centre of the image — the glyph draws them as zero-length strokes.
  const std::string text = R"({"dim": 4, "image": {"width": 320, "height": 240},
    "overlay": {"axes": {"length": 40}},
    "objects": [{"shape": "hypercube"}]})";
  const Scene s = build_scene(parse_scene(text, "axes.json"));
  const FrameRenderer renderer(s);
  FrameWorkspace workspace;
  renderer.project(0, workspace);
  const auto marks = overlay_marks(workspace.list, 0);
  ASSERT_GE(marks.size(), 1u);
  ASSERT_EQ(marks[0].kind, OverlayMark::kLines);
  ASSERT_EQ(marks[0].segments.size(), 4u);
  const auto length = [](const OverlayMark::Segment& g) {
    return std::hypot(g.bx - g.ax, g.by - g.ay);
  };
  EXPECT_NEAR(marks[0].segments[0].bx - marks[0].segments[0].ax, 40, 1e-6);  // x₀: right
  EXPECT_NEAR(marks[0].segments[1].ay - marks[0].segments[1].by, 40, 1e-6);  // x₁: up
  EXPECT_LT(length(marks[0].segments[2]), 1e-3);
  EXPECT_LT(length(marks[0].segments[3]), 1e-3);
  ASSERT_EQ(marks.size(), 5u);  // the strokes, then four labels
  EXPECT_EQ(marks[1].text, "x₀");
  EXPECT_EQ(marks[4].text, "x₃");
}

TEST(Overlay, ColorBarShowsTheMapLowAtTheBottom) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "overlay";
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "values.csv");
    csv << "x0,x1,x2,x3,v\n";
    for (int i = 0; i < 10; ++i) csv << i * 0.1 << ",0,0,0," << i << "\n";
  }
  const std::string text = R"({"dim": 4, "image": {"width": 320, "height": 240},
    "overlay": {"color_bar": {"length": 100}},
    "objects": [{"shape": {"type": "points", "file": "values.csv", "color_by": "v"}}]})";
  const Scene s = build_scene(parse_scene(text, (dir / "s.json").string(), dir.string()));
  const FrameRenderer renderer(s);
  FrameWorkspace workspace;
  renderer.project(0, workspace);
  const auto marks = overlay_marks(workspace.list, 0);
  const auto bar = std::find_if(marks.begin(), marks.end(), [](const OverlayMark& m) {
    return m.kind == OverlayMark::kColorBar;
  });
  ASSERT_NE(bar, marks.end());
  EXPECT_EQ(bar->h, 100);
  Framebuffer fb;
  renderer.render(0, workspace, fb);
  const int x = static_cast<int>(bar->x + 0.5 * bar->w);
  // A pixel fully inside the bar has the map's colour at its row centre's t (low at the bottom),
  // within 0.01: 8-bit coverage of a full pixel is exact, the rest is float rounding.
  const auto expect_map_at = [&](int y) {
    const double t = (bar->y + bar->h - (y + 0.5)) / bar->h;
    const LinearRgb c = sample_color_map(ColorMapKind::kViridis, t);
    const Rgba p = fb.at(x, y);
    EXPECT_NEAR(p.r, c.r, 0.01) << "row " << y << ", t " << t;
    EXPECT_NEAR(p.g, c.g, 0.01) << "row " << y << ", t " << t;
    EXPECT_NEAR(p.b, c.b, 0.01) << "row " << y << ", t " << t;
    return p;
  };
  const Rgba top = expect_map_at(static_cast<int>(std::ceil(bar->y)) + 1);
  const Rgba bottom = expect_map_at(static_cast<int>(std::floor(bar->y + bar->h)) - 2);
  expect_map_at(static_cast<int>(bar->y + 0.5 * bar->h));
  EXPECT_GT(top.g, 0.7f);      // viridis' yellow end
  EXPECT_LT(bottom.g, 0.01f);  // its dark purple end
  // Its numbers: 9 at the top, 4.5 in the middle, 0 at the bottom.
  std::vector<std::string> texts;
  for (const OverlayMark& m : marks)
    if (m.kind == OverlayMark::kText) texts.push_back(m.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"v", "9", "4.5", "0"}));
}

TEST(Overlay, PixelScaleScalesTheLayout) {
  Scene s = scene_from(R"("overlay": {"font_size": 12, "margin": 10, "title": "Hi"},)");
  Scene big = s;
  apply_pixel_scale(big, 3);
  FrameWorkspace w1, w3;
  const FrameRenderer r1(s), r3(big);
  r1.project(0, w1);
  r3.project(0, w3);
  const auto a = overlay_marks(w1.list, 0), b = overlay_marks(w3.list, 0);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].size, 3 * a[0].size, 1e-9);
  EXPECT_NEAR(b[0].x, 3 * a[0].x + 0.5 * (3 * 320 - 3 * 320), 1e-6 * b[0].x + 1e-6);
  EXPECT_NEAR(b[0].y, 3 * a[0].y, 1e-6 * b[0].y);
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Overlay, VectorFramesHoldTheText) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "overlay";
  fs::create_directories(dir);
  const Scene plain = scene_from("");
  const Scene titled = scene_from(R"("overlay": {"title": "Tesseract"},)");
  for (const auto* s : {&plain, &titled}) {
    const FrameRenderer renderer(*s);
    FrameWorkspace workspace;
    const std::string stem = s == &plain ? "plain" : "titled";
    write_vector_frame(renderer.items(), 0, workspace.list, dir / (stem + ".svg"),
                       VectorFormat::kSvg);
    write_vector_frame(renderer.items(), 0, workspace.list, dir / (stem + ".pdf"),
                       VectorFormat::kPdf);
  }
  // SVG: cairo 1.16 writes glyph outlines as <symbol id="glyph…"> and places each with <use>:
  // "Tesseract" has 9 glyphs, 7 different ones; cairo adds the font's .notdef box as glyph 0.
  const std::string svg = read_file(dir / "titled.svg");
  EXPECT_EQ(occurrences(read_file(dir / "plain.svg"), "#glyph"), 0u);
  EXPECT_EQ(occurrences(svg, "xlink:href=\"#glyph"), 9u);
  EXPECT_EQ(occurrences(svg, "<symbol overflow=\"visible\" id=\"glyph"), 8u);
  // PDF: real text in the embedded DejaVu Sans subset.
  const std::string pdf = read_file(dir / "titled.pdf");
  EXPECT_NE(pdf.find("DejaVuSans"), std::string::npos);
  EXPECT_EQ(read_file(dir / "plain.pdf").find("DejaVuSans"), std::string::npos);
}

// UTF-8 of one code point.
std::string utf8(std::uint32_t c) {
  std::string s;
  if (c < 0x80) {
    s += static_cast<char>(c);
  } else if (c < 0x800) {
    s += static_cast<char>(0xC0 | (c >> 6));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    s += static_cast<char>(0xE0 | (c >> 12));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (c >> 18));
    s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  }
  return s;
}

// The scene text check is the only one: text it accepts draws in every writer (the raster overlay
// for PNG, EXR and TIFF, and SVG and PDF), so no writer can fail later on text.
void draws_in_every_writer(const std::string& title, const fs::path& dir) {
  const std::string json = "\"" + title + "\"";  // title: UTF-8 without '"' or '\'
  const Scene scene = scene_from(R"("overlay": {"title": )" + json + "},");
  const Framebuffer framebuffer = render(scene);
  EXPECT_EQ(framebuffer.width(), 320);
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  write_vector_frame(renderer.items(), 0, workspace.list, dir / "title.svg", VectorFormat::kSvg);
  write_vector_frame(renderer.items(), 0, workspace.list, dir / "title.pdf", VectorFormat::kPdf);
}

TEST(OverlayText, EveryNoncharacterIsRefusedAtLoad) {
  std::vector<std::uint32_t> noncharacters;
  for (std::uint32_t c = 0xFDD0; c <= 0xFDEF; ++c) noncharacters.push_back(c);
  for (std::uint32_t plane = 0; plane <= 0x10; ++plane) {
    noncharacters.push_back(plane * 0x10000 + 0xFFFE);
    noncharacters.push_back(plane * 0x10000 + 0xFFFF);
  }
  ASSERT_EQ(noncharacters.size(), 66u);
  for (const std::uint32_t c : noncharacters) {
    EXPECT_NE(overlay_text_problem("a" + utf8(c), kMaxTitleChars).find("noncharacter"),
              std::string::npos)
        << std::hex << c;
    EXPECT_THROW(scene_from(R"("overlay": {"title": ")" + utf8(c) + R"("},)"), InputError)
        << std::hex << c;
  }
}

TEST(OverlayText, TheNeighboursOfNoncharactersDrawInEveryWriter) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "overlay_text";
  fs::create_directories(dir);
  for (const std::uint32_t c : {0xFDCFu, 0xFDF0u, 0xFFFDu, 0xFFF0u, 0xE000u, 0x1FFFDu, 0x10000u,
                                0x10FFFDu, 0x0301u, 0x1F600u, 0x00A0u, 0x200Bu}) {
    const std::string title = "a" + utf8(c) + "b";
    ASSERT_EQ(overlay_text_problem(title, kMaxTitleChars), "") << std::hex << c;
    draws_in_every_writer(title, dir);
  }
}

TEST(OverlayText, RandomTextTheCheckAcceptsDrawsInEveryWriter) {
  const unsigned seed = 20240617;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::uint32_t> code_point(0x20, 0x10FFFF);
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "overlay_text";
  fs::create_directories(dir);
  int drawn = 0;
  for (int k = 0; k < 400 && drawn < 40; ++k) {
    std::string title;
    for (int i = 0; i < 6; ++i) {
      std::uint32_t c = code_point(random);
      if (c >= 0xD800 && c <= 0xDFFF) c -= 0x800;  // no surrogates: not UTF-8
      // Mostly the planes that hold the special characters (BMP), sometimes the others.
      if (k % 3 != 0) c &= 0xFFFF;
      if (c < 0x20 || c == '"' || c == '\\' || (c >= 0xD800 && c <= 0xDFFF)) c = 'x';
      title += utf8(c);
    }
    if (!overlay_text_problem(title, kMaxTitleChars).empty()) {
      EXPECT_THROW(scene_from(R"("overlay": {"title": ")" + title + R"("},)"), InputError);
      continue;
    }
    draws_in_every_writer(title, dir);
    ++drawn;
  }
  EXPECT_EQ(drawn, 40);
}

}  // namespace
}  // namespace ndr
