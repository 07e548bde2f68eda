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
//  - title 1.3 s, counter s; vertex labels 0.85 s, up and right of their vertex dot, with a halo
//    of the background colour so that they stay legible over edges; hidden with their vertex;
//  - the axis glyph: each axis e_i of the object's frame, from the frame's centre of the object,
//    its projected direction (the difference of the projections of the origin and of a point 10⁻³
//    along e_i, eq. 14-15), scaled so that the longest is `length` px (default 3 s); a
//    foreshortened axis (one along the removed directions) is short. Each labelled beyond its tip;
//  - the legend: a swatch (0.7 s square) and the entry's text per row, rows 1.35 s apart;
//  - the colour bar: a 0.8 s wide bar of the map, low at the bottom, `length` px tall (default
//    40 % of the picture's height), the high, middle and low values beside its top, middle and
//    bottom (3 significant
//    digits), its label above.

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
  enum Kind { kText, kTextHalo, kLines, kRect, kColorBar, kLatex, kLatexHalo } kind = kText;
  LinearRgb color;                // linear light (kColorBar: the map's colours instead)
  float alpha = 1;                // straight
  std::string text;               // kText, kTextHalo: drawn at the baseline origin (x, y)
  double x = 0, y = 0, size = 0;  // size: font size (text), line width (kTextHalo, kLines)
  struct Segment {
    double ax = 0, ay = 0, bx = 0, by = 0;
  };
  std::vector<Segment> segments;              // kLines (round caps)
  double w = 0, h = 0;                        // kRect, kColorBar: the rectangle from (x, y)
  ColorMapKind map = ColorMapKind::kViridis;  // kColorBar: low at the bottom
  PixelRect box;                              // the pixels the mark may touch (clipped)
  std::string font;                           // kText, kTextHalo: the family ("": DejaVu Sans)
  std::shared_ptr<const LatexPaths> latex;    // kLatex, kLatexHalo
};

// The frame's marks, in drawing order, for the frame's draw list `list` (labels follow its
// projected vertices). Empty when the scene has no overlay.
std::vector<OverlayMark> overlay_marks(const DrawList& list, int frame);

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
