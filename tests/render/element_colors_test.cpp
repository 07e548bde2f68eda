// A mesh's colours per vertex and per edge (per_vertex_colors, per_edge_colors): each element is
// drawn in its own colour, exactly as the style's colour would draw it. Over a transparent
// background, so that a pixel's alpha is the ink's coverage.
#include <gtest/gtest.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <cmath>
#include <string>

#include "test_scenes.h"

namespace ndr {
namespace {

// A triangle in 3-D; the vertices (and so the framing) are the same in every scene built here.
Scene triangle(const std::string& shape_extra, const std::string& style) {
  const std::string text =
      R"({"dim": 3, "image": {"width": 160, "height": 120, "background_alpha": 0},
    "objects": [{"shape": {"type": "mesh",
      "vertices": [[1, 0, 0.2], [-0.5, 0.866, 0], [-0.5, -0.866, -0.2]])" +
      shape_extra + R"(}, "style": {"edge_width": 3, )" + style + "}}]}";
  return build_scene(parse_scene(text, "element_colors_test.json"));
}

using test::max_difference;
using test::render;

const char* kEdges = R"(, "edges": [[0, 1], [1, 2], [2, 0]])";

TEST(ElementColors, OneColourForEveryElementIsTheStyleColour) {
  // The same arithmetic on the same colour: bit for bit.
  const Framebuffer styled =
      render(triangle(kEdges, R"("edge_color": "#e69f00", "vertex_color": "#56b4e9")"));
  const Framebuffer listed =
      render(triangle(std::string(kEdges) +
                          R"(, "per_edge_colors": ["#e69f00", "#e69f00", "#e69f00"],
             "per_vertex_colors": ["#56b4e9", "#56b4e9", "#56b4e9"])",
                      R"("edge_color": "#ffffff", "vertex_color": "#ffffff")"));
  EXPECT_EQ(max_difference(styled, listed), 0.0f);
}

TEST(ElementColors, EachEdgeTakesItsOwnColour) {
  // Where only edge k has ink (alone, in a scene of that edge in the style's colour k), the
  // three-edge mesh with per-edge colours has that scene's pixel, within 1/255 (the same strokes;
  // only the other edges' far tails of coverage may add a little).
  const char* colors[] = {"#ff0000", "#00ff00", "#0000ff"};
  const char* edges[] = {"[[0, 1]]", "[[1, 2]]", "[[2, 0]]"};
  const std::string no_dots = R"("vertex_radius": 0)";
  const Framebuffer all = render(triangle(
      std::string(kEdges) + R"(, "per_edge_colors": ["#ff0000", "#00ff00", "#0000ff"])", no_dots));
  Framebuffer alone[3];
  for (int k = 0; k < 3; ++k)
    alone[k] = render(triangle(std::string(R"(, "edges": )") + edges[k],
                               no_dots + R"(, "edge_color": ")" + colors[k] + "\""));
  int compared[3] = {0, 0, 0};
  for (int y = 0; y < all.height(); ++y)
    for (int x = 0; x < all.width(); ++x)
      for (int k = 0; k < 3; ++k) {
        const bool others_empty =
            alone[(k + 1) % 3].pixel(x, y)[3] == 0.0f && alone[(k + 2) % 3].pixel(x, y)[3] == 0.0f;
        if (alone[k].pixel(x, y)[3] < 0.5f || !others_empty) continue;
        ++compared[k];
        for (int c = 0; c < 4; ++c)
          ASSERT_NEAR(all.pixel(x, y)[c], alone[k].pixel(x, y)[c], 1.0f / 255)
              << "edge " << k << " at " << x << "," << y;
      }
  for (int k = 0; k < 3; ++k) EXPECT_GT(compared[k], 50) << "edge " << k;
}

}  // namespace
}  // namespace ndr
