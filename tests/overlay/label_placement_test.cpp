// Label placement, legend layout, arrows and the overlay's z order (overlay/label_placement.h,
// overlay/arrow_marks.h, overlay/overlay_layout.h), measured from the boxes and marks the layout
// computed.
#include <gtest/gtest.h>
#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/css_colors.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "render/test_scenes.h"

namespace ndr {
namespace {

Scene scene_of(const std::string& text) { return build_scene(parse_scene(text, "place.json")); }

OverlayFrame frame_of(const Scene& s, int frame = 0) {
  const FrameRenderer renderer(s);
  FrameWorkspace workspace;
  renderer.project(frame, workspace);
  return overlay_frame(workspace.list, frame);
}

// 40 labels on a 5-cube's 32 projected vertices (8 vertices carry two), at 480 × 360.
std::string five_cube(const std::string& placement) {
  std::string labels;
  for (int i = 0; i < 40; ++i)
    labels += std::string(i ? ", " : "") + "{\"vertex\": " + std::to_string(i % 32) +
              ", \"text\": \"" + (i < 32 ? "v" : "w") + std::to_string(i % 32) + "\"}";
  return R"({"dim": 5, "image": {"width": 480, "height": 360, "background": "white"},
    "camera": {"projection": "orthographic", "margin": 0.12},
    "overlay": {"font_size": 11)" +
         placement + R"(},
    "objects": [{"shape": "hypercube", "keys": [{"frame": 0, "rotations":
      [[0, 2, 31], [1, 3, 23], [0, 4, 17], [2, 4, 11], [1, 4, 29]]}],
      "labels": [)" +
         labels + "]}]}";
}

int overlaps(const std::vector<OverlayLabelBox>& boxes) {
  int n = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) n += boxes[i].box.overlaps(boxes[j].box);
  return n;
}

TEST(LabelPlacement, FortyLabelsOnAFiveCubeOverlapNothing) {
  const Scene s = scene_of(five_cube(""));
  const OverlayFrame f = frame_of(s);
  ASSERT_EQ(f.labels.size(), 40u);
  EXPECT_EQ(overlaps(f.labels), 0);
  // No label covers another vertex's dot (radius 2.5 px), and each stays in the picture.
  const FrameRenderer renderer(s);
  FrameWorkspace workspace;
  renderer.project(0, workspace);
  const auto vertices = workspace.list.geometry.vertices(0);
  int covered = 0;
  for (const OverlayLabelBox& l : f.labels) {
    EXPECT_GE(l.box.x0, 0);
    EXPECT_GE(l.box.y0, 0);
    EXPECT_LE(l.box.x1, 480);
    EXPECT_LE(l.box.y1, 360);
    const std::size_t own = static_cast<std::size_t>(l.index % 32);
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      if (v == own) continue;
      const double cx = std::clamp(vertices[v].point.x, l.box.x0, l.box.x1);
      const double cy = std::clamp(vertices[v].point.y, l.box.y0, l.box.y1);
      covered += std::hypot(cx - vertices[v].point.x, cy - vertices[v].point.y) < 2.5;
    }
  }
  EXPECT_EQ(covered, 0);
}

TEST(LabelPlacement, FixedPlacementOverlapsOnTheSameScene) {
  // The same scene with placement off: the labels overlap (so the test above can fail).
  const OverlayFrame f = frame_of(scene_of(five_cube(R"(, "label_placement": "fixed")")));
  ASSERT_EQ(f.labels.size(), 40u);
  EXPECT_GT(overlaps(f.labels), 5);
}

TEST(LabelPlacement, CrowdedAxisGlyphLabelsOverlapNothing) {
  // 8-D, no rotation: x₂ … x₇ are removed axes, of zero length, whose labels all start at the
  // glyph's centre; x₀ and x₁ nearly coincide after a small rotation of x₁ towards x₀.
  for (const char* rotation : {"[]", "[[0, 1, 80], [2, 0, 3], [3, 1, 2]]"}) {
    const Scene s = scene_of(std::string(R"({"dim": 8, "image": {"width": 480, "height": 360},
          "overlay": {"axes": true},
          "objects": [{"shape": "cross-polytope", "keys": [{"frame": 0, "rotations": )") +
                             rotation + "}]}]}");
    const OverlayFrame f = frame_of(s);
    ASSERT_EQ(f.labels.size(), 8u) << rotation;
    EXPECT_EQ(overlaps(f.labels), 0) << rotation;
    for (const OverlayLabelBox& l : f.labels) {
      EXPECT_GE(l.box.x0, 0) << l.text;
      EXPECT_LE(l.box.y1, 360) << l.text;
    }
  }
}

TEST(LabelPlacement, AnchorAndOffsetFixALabel) {
  const Scene s = scene_of(R"({"dim": 4, "image": {"width": 320, "height": 240},
    "overlay": {"font_size": 12},
    "objects": [{"shape": "hypercube", "labels": [
      {"vertex": 3, "text": "A", "anchor": "left"},
      {"vertex": 3, "text": "B", "anchor": "center", "offset": [0, 40]}]}]})");
  const FrameRenderer renderer(s);
  FrameWorkspace workspace;
  renderer.project(0, workspace);
  const PixelPoint v = workspace.list.geometry.vertices(0)[3].point;
  const OverlayFrame f = frame_of(s);
  ASSERT_EQ(f.labels.size(), 2u);
  EXPECT_LT(f.labels[0].box.x1, v.x);  // left of the dot, vertically centred
  EXPECT_NEAR(0.5 * (f.labels[0].box.y0 + f.labels[0].box.y1), v.y, 2);
  EXPECT_NEAR(0.5 * (f.labels[1].box.x0 + f.labels[1].box.x1), v.x, 1e-9);  // centred
  EXPECT_NEAR(0.5 * (f.labels[1].box.y0 + f.labels[1].box.y1), v.y + 40, 2);
}

TEST(Legend, OrderAndColumns) {
  const std::string objects = R"("objects": [{"name": "a", "shape": "hypercube"},
      {"name": "b", "shape": "simplex"}, {"name": "c", "shape": "cross-polytope"}]})";
  const auto texts = [](const OverlayFrame& f) {
    std::vector<std::pair<std::string, double>> out;
    for (const OverlayMark& m : f.marks)
      if (m.kind == OverlayMark::kText) out.push_back({m.text, m.x});
    return out;
  };
  const auto plain =
      texts(frame_of(scene_of(R"({"dim": 4, "overlay": {"legend": true},)" + objects)));
  ASSERT_EQ(plain.size(), 3u);
  EXPECT_EQ(plain[0].first + plain[1].first + plain[2].first, "abc");
  const auto ordered = texts(
      frame_of(scene_of(R"({"dim": 4, "overlay": {"legend": {"order": ["c", "a"]}},)" + objects)));
  ASSERT_EQ(ordered.size(), 3u);
  EXPECT_EQ(ordered[0].first + ordered[1].first + ordered[2].first, "cab");
  const auto columns = texts(frame_of(scene_of(
      R"({"dim": 4, "overlay": {"legend": {"columns": 2, "position": "top-left"}},)" + objects)));
  ASSERT_EQ(columns.size(), 3u);  // a, b in the first column; c in the second
  EXPECT_EQ(columns[0].second, columns[1].second);
  EXPECT_GT(columns[2].second, columns[0].second + 5);
}

// "position": "best" keeps the legend off the other overlay items: with a title across the top,
// the top corners (which the legend takes first) meet it, so the legend goes to a bottom corner.
TEST(Legend, BestKeepsOffTheTitle) {
  const Scene s = scene_of(R"({"dim": 4, "image": {"width": 320, "height": 240},
    "overlay": {"font_size": 14, "legend": {"position": "best"},
      "title": "A title long enough to run from one corner of the frame to the other"},
    "objects": [{"name": "a 4-cube", "shape": "hypercube"}]})");
  const OverlayFrame f = frame_of(s);
  PixelRect title{}, legend{};
  for (const OverlayMark& m : f.marks) {
    if (m.kind == OverlayMark::kText && m.text.rfind("A title", 0) == 0) title = m.box;
    if (m.kind == OverlayMark::kText && m.text == "a 4-cube") legend = m.box;
  }
  ASSERT_GT(title.x1, title.x0);
  ASSERT_GT(legend.x1, legend.x0);
  EXPECT_GT(legend.y0, 120) << "the legend should be in a bottom corner";
  EXPECT_TRUE(legend.y0 >= title.y1 || legend.x1 <= title.x0 || legend.x0 >= title.x1);
}

// The arrow's head: the filled triangle's length (tip to the base's middle) in pixels.
double head_length(const OverlayFrame& f) {
  for (const OverlayMark& m : f.marks)
    if (m.kind == OverlayMark::kPolygon) {
      const double bx = 0.5 * (m.points[1].x + m.points[2].x);
      const double by = 0.5 * (m.points[1].y + m.points[2].y);
      return std::hypot(m.points[0].x - bx, m.points[0].y - by);
    }
  return -1;
}
double shaft_length(const OverlayFrame& f) {
  for (const OverlayMark& m : f.marks)
    if (m.kind == OverlayMark::kLines && !m.segments.empty())
      return std::hypot(m.segments[0].bx - m.segments[0].ax, m.segments[0].by - m.segments[0].ay);
  return -1;
}

TEST(Arrows, HeadKeepsItsPixelSizeAcrossZoom) {
  const auto scene_at = [](const std::string& scale) {
    return scene_of(R"({"dim": 4, "image": {"width": 400, "height": 300},
      "camera": {"projection": "orthographic", "scale": )" +
                    scale + R"(},
      "objects": [{"shape": "hypercube", "arrows": [
        {"from": [0, 0, 0, 0], "vector": [0.8, 0.5, 0.3, 0.1], "width": 2}]}]})");
  };
  const OverlayFrame near = frame_of(scene_at("200")), far = frame_of(scene_at("60"));
  // L = 6 + 4 × 2 = 14 px at both zooms; the shaft scales with the zoom.
  EXPECT_NEAR(head_length(near), 14, 1e-9);
  EXPECT_NEAR(head_length(far), 14, 1e-9);
  EXPECT_GT(shaft_length(near), 2.5 * shaft_length(far));
}

TEST(Arrows, ZOrderChangesWhichIsOnTop) {
  // A wide red arrow across the top-left legend's lime swatch: arrows are drawn first, so at z 0
  // the swatch is on top; with the arrow's z 1 the arrow is.
  const auto scene_with = [](const std::string& z) {
    return scene_of(R"({"dim": 4, "image": {"width": 200, "height": 150, "background": "black"},
      "camera": {"projection": "orthographic", "scale": 100},
      "overlay": {"legend": {"anchor": "top-left", "size": 30}},
      "objects": [{"name": "x", "shape": "hypercube",
        "style": {"edge_color": "lime", "edge_width": 0, "vertex_radius": 0},
        "arrows": [{"from": [0, 0, 0, 0], "to": [-1.2, 0.9, 0, 0], "width": 40,
                    "color": "red", "z": )" +
                    z + "}]}]}");
  };
  for (const char* z : {"0", "1"}) {
    const Scene s = scene_with(z);
    const OverlayFrame f = frame_of(s);
    const OverlayMark* swatch = nullptr;
    for (const OverlayMark& m : f.marks)
      if (m.kind == OverlayMark::kRect) swatch = &m;
    ASSERT_NE(swatch, nullptr);
    const Framebuffer fb = test::render(s);
    const float* p = fb.pixel(static_cast<int>(swatch->x + 0.5 * swatch->w),
                              static_cast<int>(swatch->y + 0.5 * swatch->h));
    if (std::string(z) == "0") {
      EXPECT_LT(p[0], 0.1f) << "the lime swatch should be on top";
      EXPECT_GT(p[1], 0.5f);
    } else {
      EXPECT_GT(p[0], 0.5f) << "the red arrow should be on top";
      EXPECT_LT(p[1], 0.1f);
    }
  }
}

TEST(CssColors, AllNamesEqualTheSpecsValues) {
  // tests/scene/data/css_color4_named_colors.txt: the list typed from CSS Color 4 §6.1, checked
  // against Pillow's table by tests/python/test_css_colors.py.
  std::ifstream in(std::filesystem::path(NDRENDER_SOURCE_DIR) /
                   "tests/scene/data/css_color4_named_colors.txt");
  ASSERT_TRUE(in);
  std::string name, hex;
  int count = 0;
  while (in >> name >> hex) {
    ++count;
    const auto rgb = css_named_color(name);
    ASSERT_TRUE(rgb) << name;
    EXPECT_EQ(*rgb, std::stoul(hex, nullptr, 16)) << name;
  }
  EXPECT_EQ(count, 148);
  EXPECT_EQ(css_named_colors().size(), 148u);
  EXPECT_EQ(css_named_color("SteelBlue"), css_named_color("steelblue"));
  EXPECT_FALSE(css_named_color("transparent"));
  EXPECT_EQ(css_color_hint("stealblue"), " (did you mean \"steelblue\"?)");
}

TEST(CssColors, NamesWorkWhereverAColourIs) {
  const Scene s = scene_of(R"({"dim": 4, "image": {"background": "White"},
    "overlay": {"color": "rebeccapurple"},
    "objects": [{"shape": "hypercube", "style": {"edge_color": "RED"}}]})");
  EXPECT_FLOAT_EQ(s.image.background.r, 1.0f);
  EXPECT_FLOAT_EQ(s.objects[0].style.edge_color.r, 1.0f);
  EXPECT_FLOAT_EQ(s.objects[0].style.edge_color.g, 0.0f);
  EXPECT_TRUE(s.overlay.color_given);
}

}  // namespace
}  // namespace ndr
