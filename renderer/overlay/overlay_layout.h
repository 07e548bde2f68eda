#pragma once
// overlay_layout: one frame's overlay (scene/overlay.h) as marks in pixels — text runs, line
// segments, filled rectangles and a colour-map bar — that both the rasteriser
// (overlay_raster.h) and the vector writer (vector_frame_writer.h) draw with cairo, in the same
// order, with the same font (text_font.h): so text sits in the same place in PNG, EXR, SVG and PDF.
//
// Layout (s = the font size, m = the margin, both × pixel_scale):
//  - an item anchored at a corner or side sits m from the picture's edges there (centred along a
//    side, or in the picture for "center"), then moved by its offset; its box is its text's logical
//    extent (advance × ascent + descent), so the baseline does not move between frames; a title or
//    counter wider than the picture within its margins is made smaller to fit;
//  - title 1.3 s, counter s; vertex labels 0.85 s beside their vertex dot where they overlap
//    nothing (label_placement.h), with a halo of the background colour so that they stay legible
//    over edges (every label's halo is drawn before any label's text, and leaves the trail dots
//    under it undrawn); hidden with their vertex;
//  - arrows (arrow_marks.h), with their labels placed as vertex labels are, at the tip;
//  - the axis glyph: each axis e_i of the object's frame, from the frame's centre of the object,
//    its projected direction (the difference of the projections of the origin and of a point 10⁻³
//    along e_i, eq. 14-15), scaled so that the longest is `length` px (default 3 s); a
//    foreshortened axis (one along the removed directions) is short. Each labelled beyond its tip,
//    moved outwards or made smaller where labels would overlap (label_placement.h);
//  - the legend: a swatch (0.7 s square) and the entry's text per row, rows 1.35 s apart, in
//    `columns` columns filled top to bottom, 1.2 s apart; "best" puts it in the corner (top-right,
//    top-left, bottom-right, bottom-left, the first of the least) whose box covers the fewest
//    vertex dots and edges;
//  - drawing order: arrows, labels, axis glyph, legend, colour bar, title, counter; then a stable
//    sort by each item's z (higher on top), so z only reorders items whose z differ;
//  - the colour bar: a 0.8 s wide bar of the map, low at the bottom, `length` px tall (default
//    40 % of the picture's height), the high, middle and low values beside its top, middle and
//    bottom (3 significant
//    digits), its label above.

#include <ndrender/overlay/label_placement.h>
#include <ndrender/overlay/latex_paths.h>
#include <ndrender/raster/draw_list.h>

#include <memory>
#include <string>
#include <vector>

// cairo's context, declared as cairo.h does (cairo is a private dependency of ndrender_lib).
typedef struct _cairo cairo_t;

namespace ndr {

struct OverlayMark {
  // kLatex, kLatexHalo: a text typeset by LaTeX (latex_paths.h), filled or stroked as kText and
  // kTextHalo are, its baseline's left end at (x, y).
  enum Kind {
    kText,
    kTextHalo,
    kLines,
    kRect,
    kColorBar,
    kPolygon,
    kLatex,
    kLatexHalo
  } kind = kText;
  LinearRgb color;                // linear light (kColorBar: the map's colours instead)
  float alpha = 1;                // straight
  std::string text;               // kText, kTextHalo: drawn at the baseline origin (x, y)
  double x = 0, y = 0, size = 0;  // size: font size (text), line width (kTextHalo, kLines)
  struct Segment {
    double ax = 0, ay = 0, bx = 0, by = 0;
  };
  std::vector<Segment> segments;  // kLines (round caps)
  struct Point {
    double x = 0, y = 0;
  };
  std::vector<Point> points;  // kPolygon: its corners, filled
  struct Circle {
    double x = 0, y = 0, r = 0;
  };
  std::vector<Circle> holes;  // kTextHalo: left undrawn (the trail dots under a halo)
  float z = 0;                // drawing order (see above): higher is drawn later
  double w = 0, h = 0;        // kRect, kColorBar: the rectangle from (x, y)
  ColorMapKind map = ColorMapKind::kViridis;  // kColorBar: low at the bottom
  PixelRect box;                              // the pixels the mark may touch (clipped)
  std::string font;                           // kText, kTextHalo: the family ("": DejaVu Sans)
  std::shared_ptr<const LatexPaths> latex;    // kLatex, kLatexHalo
};

// The frame's marks, in drawing order, for the frame's draw list `list` (labels follow its
// projected vertices). Empty when the scene has no overlay.
std::vector<OverlayMark> overlay_marks(const DrawList& list, int frame);

// A label's box as the layout placed it (label_placement.h): a vertex label (object, index into
// its labels), an axis glyph's label (index: the axis), or an arrow's (object, arrow).
struct OverlayLabelBox {
  enum Kind { kVertex, kAxis, kArrow } kind = kVertex;
  int object = -1, index = 0;
  std::string text;
  LabelBox box;
};
struct OverlayFrame {
  std::vector<OverlayMark> marks;
  std::vector<OverlayLabelBox> labels;
};
// The marks and the labels' boxes of the frame.
OverlayFrame overlay_frame(const DrawList& list, int frame);

// The mark's path on `cr`, filled or stroked with the current source (kColorBar: its own
// gradient, for vector output; the rasteriser fills its rectangle and colours it per row).
void draw_overlay_mark(cairo_t* cr, const OverlayMark& mark);

// The counter's text at `frame` (its format's fields filled in).
std::string overlay_counter_text(const Scene& scene, int frame);

// The font size and margin of the frame's overlay, in pixels.
double overlay_font_size(const Scene& scene);
// The text's colour: the overlay's, or light on a dark (or transparent) background and dark on a
// light one.
LinearRgb overlay_text_color(const Scene& scene);

}  // namespace ndr
