#pragma once
// arrow_marks: an object's arrows (scene key "arrows", scene/overlay.h ObjectArrow) as overlay
// marks: each end posed with the object at the frame's time and projected through the scene's
// chain and framing (view_from_object, ProjectionChain::project, Framing::pixel_from_image) —
// the same maps as its vertices — then drawn in 2-D as a straight shaft (round-capped, `width`
// px) and a filled triangular head at the tip whose size is fixed in pixels:
//     head length L = 6 + 4 × width,  head width 0.8 L   (× pixel_scale)
// so zooming the camera changes the shaft's length, never the head. An arrow projected shorter
// than L gets a head as long as the arrow. An arrow with an end behind an eye (or at a
// stereographic pole) is not drawn; under a stereographic chain the shaft is the straight line
// between the projected ends (not the curve the n-D segment maps to).

#include <ndrender/overlay/overlay_layout.h>

#include <vector>

namespace ndr {

// One arrow of the frame, in pixels.
struct FrameArrow {
  int object = 0, index = 0;
  double ax = 0, ay = 0, bx = 0, by = 0;  // tail, tip
  double head_length = 0, head_width = 0, width = 0;
  LinearRgb color;
  float z = 0;
};

// The frame's arrows, object by object; `text_color` is the default colour.
std::vector<FrameArrow> frame_arrows(const DrawList& list, int frame, const LinearRgb& text_color);

// The arrow's shaft (kLines) and head (kPolygon), appended to `out`.
void append_arrow_marks(const FrameArrow& arrow, int width, int height,
                        std::vector<OverlayMark>& out);

}  // namespace ndr
