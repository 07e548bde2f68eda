// Colours per element in the scene (scenes/README.md, "OFF colours"): an OFF file's vertex, face
// and edge colours, the style's colour for the elements without one, and per_vertex_colors /
// per_edge_colors (a list or a map by index) over them, for off and mesh shapes.
#include <gtest/gtest.h>
#include <ndrender/core/srgb.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <filesystem>
#include <string>

#include "scene_text.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

Scene build_off_scene(const std::string& text) {
  return test::build_scene_text(text, "tests/data/off");
}

std::string off_scene_error_of(const std::string& text) {
  return test::scene_error(text, "tests/data/off");
}

// One object in 3-D: the shape's keys after its type, and its style.
std::string scene(const std::string& shape, const std::string& style = "") {
  return R"({"dim": 3, "objects": [{"shape": {"type": )" + shape + R"(}, "style": {)" + style +
         "}}]}";
}

const char* kStyle =
    R"("vertex_color": "#808080", "edge_color": "#404040", "face_color": "#0072b2")";

// The colours are those of the sRGB decode the scene uses for every colour: compared exactly.
void expect_rgb(const LinearRgb& c, double r, double g, double b) {
  EXPECT_EQ(c.r, srgb_decode(r));
  EXPECT_EQ(c.g, srgb_decode(g));
  EXPECT_EQ(c.b, srgb_decode(b));
}

TEST(OffColorsScene, TheFilesColoursWithTheStylesForTheRest) {
  const Scene s =
      build_off_scene(scene(R"("off", "file": "two_triangles.off")", kStyle + std::string(R"(,
      "face_opacity": 0.5)")));
  const SceneObject& o = s.objects[0];
  ASSERT_EQ(o.vertex_colors.size(), 6u);
  expect_rgb(o.vertex_colors[0], 1, 0, 0);
  expect_rgb(o.vertex_colors[1], 0, 1, 0);
  expect_rgb(o.vertex_colors[2], 128 / 255.0, 128 / 255.0, 128 / 255.0);  // the style's
  expect_rgb(o.vertex_colors[3], 0, 0, 1);
  ASSERT_EQ(o.face_colors.size(), 2u);
  expect_rgb(o.face_colors[0], 230 / 255.0, 159 / 255.0, 0);
  expect_rgb(o.face_colors[1], 0, 0x72 / 255.0, 0xb2 / 255.0);  // the style's
  EXPECT_TRUE(o.edge_colors.empty());  // the file colours no edge: the style's edge_color
  // Without face_opacity the faces are not drawn, and their colours not built.
  const Scene no_faces = build_off_scene(scene(R"("off", "file": "two_triangles.off")", kStyle));
  EXPECT_TRUE(no_faces.objects[0].face_colors.empty());
  EXPECT_EQ(no_faces.objects[0].vertex_colors.size(), 6u);
  // A file without colours leaves all three to the style.
  const Scene plain = build_off_scene(R"({"dim": 4, "objects": [{"shape": {"type": "off",
      "file": "../../../scenes/data/duoprism_5_6.off"}}]})");
  EXPECT_TRUE(plain.objects[0].vertex_colors.empty());
  EXPECT_TRUE(plain.objects[0].face_colors.empty());
  EXPECT_TRUE(plain.objects[0].edge_colors.empty());
}

TEST(OffColorsScene, AnEdgeListFileColoursItsEdges) {
  const Scene s = build_off_scene(scene(R"("off", "file": "colored_edges.off")", kStyle));
  const SceneObject& o = s.objects[0];
  ASSERT_EQ(o.edge_colors.size(), 3u);
  expect_rgb(o.edge_colors[0], 1, 0, 0);
  expect_rgb(o.edge_colors[1], 0x40 / 255.0, 0x40 / 255.0, 0x40 / 255.0);  // the style's
  expect_rgb(o.edge_colors[2], 0, 0, 1);
  EXPECT_TRUE(o.vertex_colors.empty());
}

TEST(OffColorsScene, TheScenesKeysWinOverTheFile) {
  // A list replaces every colour; a map only the elements it names.
  const Scene listed =
      build_off_scene(scene(R"("off", "file": "two_triangles.off", "per_vertex_colors":
      ["#ffffff", "#ffffff", "#ffffff", "#ffffff", "#ffffff", "#ffffff"])",
                            kStyle));
  for (const LinearRgb& c : listed.objects[0].vertex_colors) expect_rgb(c, 1, 1, 1);
  const Scene mapped = build_off_scene(scene(
      R"("off", "file": "two_triangles.off", "per_vertex_colors": {"0": "#ffffff", "5": [0, 0, 1]})",
      kStyle));
  const SceneObject& o = mapped.objects[0];
  ASSERT_EQ(o.vertex_colors.size(), 6u);
  expect_rgb(o.vertex_colors[0], 1, 1, 1);  // the scene's, over the file's red
  expect_rgb(o.vertex_colors[1], 0, 1, 0);  // the file's
  expect_rgb(o.vertex_colors[2], 128 / 255.0, 128 / 255.0, 128 / 255.0);  // the style's
  expect_rgb(o.vertex_colors[5], 0, 0, 1);  // the scene's, where the file has none
  // Edges in order of first appearance in the faces: edge 3 is 3–4, the first side of face 1.
  const Scene edges = build_off_scene(
      scene(R"("off", "file": "two_triangles.off", "per_edge_colors": {"3": "#ff0000"})", kStyle));
  ASSERT_EQ(edges.objects[0].mesh.edges.size(), 6u);
  EXPECT_EQ(edges.objects[0].mesh.edges[3], (Edge{3, 4}));
  ASSERT_EQ(edges.objects[0].edge_colors.size(), 6u);
  expect_rgb(edges.objects[0].edge_colors[3], 1, 0, 0);
  expect_rgb(edges.objects[0].edge_colors[0], 0x40 / 255.0, 0x40 / 255.0, 0x40 / 255.0);
}

TEST(OffColorsScene, AMeshTakesTheMapFormToo) {
  const Scene s = build_off_scene(scene(R"("mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
      "edges": [[0, 1], [1, 2]], "per_vertex_colors": {"2": "#ff0000"},
      "per_edge_colors": {"0": "#0000ff"})",
                                        kStyle));
  const SceneObject& o = s.objects[0];
  ASSERT_EQ(o.vertex_colors.size(), 3u);
  expect_rgb(o.vertex_colors[0], 128 / 255.0, 128 / 255.0, 128 / 255.0);
  expect_rgb(o.vertex_colors[2], 1, 0, 0);
  ASSERT_EQ(o.edge_colors.size(), 2u);
  expect_rgb(o.edge_colors[0], 0, 0, 1);
  expect_rgb(o.edge_colors[1], 0x40 / 255.0, 0x40 / 255.0, 0x40 / 255.0);
  // An empty map colours nothing itself: every element in the style's colour.
  const Scene empty = build_off_scene(
      scene(R"("mesh", "vertices": [[0, 0, 0], [1, 0, 0]], "per_vertex_colors": {})", kStyle));
  ASSERT_EQ(empty.objects[0].vertex_colors.size(), 2u);
  expect_rgb(empty.objects[0].vertex_colors[1], 128 / 255.0, 128 / 255.0, 128 / 255.0);
}

TEST(OffColorsScene, AnObjectThatDrawsItsCellsUsesNoFileColours) {
  const Scene s = build_off_scene(R"({"dim": 4, "objects": [{"shape": {"type": "off",
      "file": "colored_tetrahedron.off"}, "style": {"cell_colors": ["#00ff00"]}}]})");
  const SceneObject& o = s.objects[0];
  EXPECT_TRUE(o.vertex_colors.empty());
  ASSERT_FALSE(o.face_colors.empty());  // the cell's, for every face of its shrunk copy
  for (const LinearRgb& c : o.face_colors) expect_rgb(c, 0, 1, 0);
  // Without the cell keys the file's colours are used.
  const Scene plain = build_off_scene(R"({"dim": 4, "objects": [{"shape": {"type": "off",
      "file": "colored_tetrahedron.off"}, "style": {"face_opacity": 1}}]})");
  ASSERT_EQ(plain.objects[0].face_colors.size(), 4u);
  expect_rgb(plain.objects[0].face_colors[3], 1, 0, 0);
}

TEST(OffColorsScene, ErrorsPointAtTheKey) {
  const std::string off = R"("off", "file": "two_triangles.off", )";
  // test.json:1:… is the one line of the scene text: column 101 is the key's opening quote, 106
  // its value's (100 the value of per_vertex_colors).
  EXPECT_EQ(off_scene_error_of(scene(off + R"("per_vertex_colors": {"6": "#ffffff"})")),
            "test.json:1:101: /objects/0/shape/per_vertex_colors/6: \"per_vertex_colors\" has the "
            "key \"6\"; expected a vertex index 0 … "
            "5 (the object has 6 vertices)");
  EXPECT_EQ(
      off_scene_error_of(scene(off + R"("per_edge_colors": {"99999999999999999999": "#ffffff"})")),
      "test.json:1:99: /objects/0/shape/per_edge_colors/99999999999999999999: "
      "\"per_edge_colors\" has the key \"99999999999999999999\"; expected "
      "an edge index 0 … 5 (the object has 6 edges)");
  for (const char* key : {"x", "-1", "01", "", "1.0", " 1"})
    EXPECT_EQ(
        off_scene_error_of(scene(off + R"("per_vertex_colors": {")" + key + R"(": "#ffffff"})")),
        "test.json:1:101: /objects/0/shape/per_vertex_colors/" + std::string(key) +
            ": \"per_vertex_colors\" has the key \"" + std::string(key) +
            "\"; expected vertex indices as keys, written in decimal (\"0\", \"12\": no "
            "sign, no leading zero)");
  EXPECT_EQ(off_scene_error_of(scene(off + R"("per_vertex_colors": {"1": "#12345"})")),
            "test.json:1:106: /objects/0/shape/per_vertex_colors/1: \"1\" is \"#12345\", not a "
            "colour; expected a colour \"#rrggbb\" or "
            "[r, g, b] with sRGB components 0 … 1, or a CSS colour name");
  EXPECT_EQ(off_scene_error_of(scene(off + R"("per_vertex_colors": {"1": [0, 2, 0]})")),
            "test.json:1:106: /objects/0/shape/per_vertex_colors/1: \"per_vertex_colors\"[1] has "
            "the component 2; expected sRGB components 0 … 1, or "
            "\"#rrggbb\"");
  EXPECT_EQ(off_scene_error_of(scene(off + R"("per_vertex_colors": ["#ffffff"])")),
            "test.json:1:100: /objects/0/shape/per_vertex_colors: \"per_vertex_colors\" has 1 "
            "colours; expected one per vertex (6), "
            "or a map {\"<index>\": colour, …} for some of them");
  EXPECT_EQ(off_scene_error_of(scene(off + R"("per_vertex_colors": "#ffffff")")),
            "test.json:1:100: /objects/0/shape/per_vertex_colors: \"per_vertex_colors\" is the "
            "string \"#ffffff\"; expected a list of "
            "colours [\"#rrggbb\", …], one per vertex, or a map {\"<vertex index>\": \"#rrggbb\", "
            "…}");
  // With drawn cells the scene's colours are refused, for an OFF shape as for a mesh.
  EXPECT_EQ(off_scene_error_of(R"({"dim": 4, "objects": [{"shape": {"type": "off", "file":
      "colored_tetrahedron.off", "per_edge_colors": {"0": "#ffffff"}}, "style": {"cell_shrink": 0.2}}]})"),
            "test.json:2:53: /objects/0/shape/per_edge_colors: colours per vertex or edge cannot "
            "colour drawn cells (the shrunk "
            "cells replace the mesh); expected cell_colors instead");
}

}  // namespace
}  // namespace ndr
