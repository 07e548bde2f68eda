// An OFF file's colours reach the pixels (scenes/README.md, "OFF colours"): each coloured vertex
// and face is drawn exactly as a mesh with that colour draws it, the others in the style's colour.
// tests/data/off/two_triangles.off: two triangles far apart, vertices 0, 1, 3 and face 0 coloured.
#include <gtest/gtest.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "test_scenes.h"

namespace ndr {
namespace {

using test::render;

// The same vertices as the OFF file, for the mesh scenes that draw what it should look like.
const char* kVertices =
    R"([[-1, -1, 0], [-0.2, -1, 0], [-1, -0.2, 0], [0.2, 1, 0], [1, 1, 0], [1, 0.2, 0]])";

Framebuffer render_scene(const std::string& shape, const std::string& style) {
  const std::string text =
      R"({"dim": 3, "image": {"width": 160, "height": 120, "background_alpha": 0},
    "objects": [{"shape": )" +
      shape + R"(, "style": {)" + style + "}}]}";
  return render(build_scene(
      parse_scene(text, "off_colors_test.json",
                  (std::filesystem::path(NDRENDER_SOURCE_DIR) / "tests/data/off").string())));
}

const char* kOff = R"({"type": "off", "file": "two_triangles.off"})";

bool same_pixel(const Framebuffer& a, const Framebuffer& b, int x, int y, float tolerance = 0) {
  for (int c = 0; c < 4; ++c)
    if (!(std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]) <= tolerance)) return false;
  return true;
}

TEST(OffColors, VertexColoursAreDrawnAsAMeshsPerVertexColours) {
  // Dots only; vertex 2, 4 and 5 have no colour in the file: the style's, #808080.
  const std::string dots = R"("edge_width": 0, "vertex_radius": 6, "vertex_color": "#808080")";
  const Framebuffer off = render_scene(kOff, dots);
  const Framebuffer mesh = render_scene(
      std::string(R"({"type": "mesh", "vertices": )") + kVertices +
          R"(, "per_vertex_colors": ["#ff0000", "#00ff00", "#808080", "#0000ff", "#808080",
          "#808080"]})",
      dots);
  const Framebuffer grey =
      render_scene(std::string(R"({"type": "mesh", "vertices": )") + kVertices + "}", dots);
  // The same dots in the same colours, composited the same way: bit for bit.
  int coloured = 0;
  for (int y = 0; y < off.height(); ++y)
    for (int x = 0; x < off.width(); ++x) {
      ASSERT_TRUE(same_pixel(off, mesh, x, y)) << x << "," << y;
      coloured += !same_pixel(off, grey, x, y);
    }
  EXPECT_GT(coloured, 3 * 50);  // three 6 px dots (about 113 px each) not in the style's grey
}

TEST(OffColors, FaceColoursAreDrawnAsTheStylesFaceColourWouldBe) {
  // Faces only: face 0 is #e69f00 in the file, face 1 takes the style's #0072b2. As the triangles
  // are far apart, each pixel is that of a mesh drawn all in one colour or the other. The file's
  // two colours go through the A-buffer, each one-colour mesh through the transmittance path
  // (face_transmittance.h): one face a pixel, so they agree within its bound (7·1 + 4)·2⁻²⁴ =
  // 6.6·10⁻⁷ per channel, not bit for bit.
  const float rounding = 1e-6f;
  const std::string faces = R"("edge_width": 0, "vertex_radius": 0, "face_opacity": 1)";
  const Framebuffer off = render_scene(kOff, faces + R"(, "face_color": "#0072b2")");
  const std::string mesh = std::string(R"({"type": "mesh", "vertices": )") + kVertices +
                           R"(, "faces": [[0, 1, 2], [3, 4, 5]]})";
  const Framebuffer orange = render_scene(mesh, faces + R"(, "face_color": "#e69f00")");
  const Framebuffer blue = render_scene(mesh, faces + R"(, "face_color": "#0072b2")");
  int as_orange = 0, as_blue = 0;
  for (int y = 0; y < off.height(); ++y)
    for (int x = 0; x < off.width(); ++x) {
      const bool o = same_pixel(off, orange, x, y, rounding),
                 b = same_pixel(off, blue, x, y, rounding);
      ASSERT_TRUE(o || b) << x << "," << y;
      as_orange += o && !b;
      as_blue += b && !o;
    }
  // Each triangle covers hundreds of pixels at this size (legs 0.8 of the 2.8-unit-wide pair).
  EXPECT_GT(as_orange, 200);
  EXPECT_GT(as_blue, 200);
}

}  // namespace
}  // namespace ndr
