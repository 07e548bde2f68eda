#pragma once
// PovSceneWriter: one frame of the 3-D view as a POV-Ray 3.7 scene (.pov source text).
//
// The frame is plain data: the matched camera (pov_camera.h), the background, and strokes —
// edges as cones/cylinders between two 3-D points, vertices and trail dots as spheres — each with
// its own straight (not premultiplied) linear colour and transmit (see PovColor). Two looks:
//  - kFlat: unlit flat colour, `finish { ambient 0 emission 1 diffuse 0 }` and no lights, so a
//    pixel's colour is the stroke's colour and its coverage — the look of ndrender's rasteriser,
//    used by the cross-check;
//  - kBeauty: two lights, diffuse and specular shading, for a "real" ray-traced render.
// `global_settings { assumed_gamma 1.0 }` makes the colours linear light; POV-Ray writes the PNG
// sRGB-encoded, as ndrender does.
//
// Faces are mesh2 objects: one per object, its vertices, one texture per distinct colour and a
// texture index per triangle. A flat triangle is one surface, so its transmit is 1 − opacity
// (pov_exporter.cpp). Scenes with faces raise max_trace_level to 256 (POV-Ray's default, 5,
// would turn the sixth translucent layer a ray crosses black); adc_bailout (1/255) still ends a ray
// once what lies behind cannot change the pixel.
//
// A stroke whose ends coincide is left out: POV-Ray stops the whole parse at a degenerate
// cylinder or cone ("Degenerate cylinder", exit 1).

#include <ndrender/export/pov_camera.h>
#include <ndrender/scene/scene.h>

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ndr {

struct PovColor {
  float r = 1, g = 1, b = 1;  // straight linear RGB
  float transmit = 0;  // per surface: √(1 − opacity), a ray crosses two (pov_exporter.cpp)
};

// A cone from a (radius ra) to b (radius rb); a cylinder when the radii are equal.
struct PovStroke {
  Eigen::Vector3d a, b;
  double ra = 0, rb = 0;
  PovColor color;
};

struct PovDot {
  Eigen::Vector3d centre;
  double radius = 0;
  PovColor color;
};

// Triangles over shared vertices, each with its colour (faces and cells of one object).
struct PovMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<PovColor> colors;  // one per triangle
};

enum class PovLook { kFlat, kBeauty };

struct PovFrame {
  std::string title;  // a comment line at the top (scene, frame); any text, see pov_comment_text
  int width = 0, height = 0;
  LinearRgb background;
  PovCamera camera;
  PovLook look = PovLook::kFlat;
  std::vector<PovStroke> strokes;
  std::vector<PovDot> dots;
  std::vector<PovMesh> meshes;
};

// Whether POV-Ray would reject the stroke as degenerate (zero length or zero radius).
bool is_degenerate(const PovStroke& stroke);

// `text` made safe for one `//` comment line of SDL: every byte outside printable ASCII (newlines,
// carriage returns, control characters and all of UTF-8's multi-byte sequences), every double
// quote and every backslash becomes '?', so nothing in it can end the comment and start a
// directive (#fopen, #write …).
// Scene strings reach a .pov only through here; the writer never emits one outside a comment.
std::string pov_comment_text(std::string_view text);

// The .pov source text. Strokes for which is_degenerate() holds are skipped.
std::string pov_source(const PovFrame& frame);

}  // namespace ndr
