#pragma once
// LatexPaths: one text typeset by LaTeX (overlay/latex_typesetter.h), as the outlines dvisvgm
// --no-fonts writes for its page, read back by a small strict parser of that SVG.
//
// Why a parser of our own and not librsvg: the outlines become the overlay's own cairo paths, so
// the raster frames fill them with the overlay's coverage and colour and the SVG and PDF writers
// write them as <path>s (never an embedded picture, never a <script>), with no new library; and
// what is read is small and checked, where librsvg would take any SVG. The parser accepts only
// what dvisvgm writes for text: <svg>, <defs>, <g> (without transform), <path d id>, <use x y
// xlink:href="#id"> of a path defined before, <rect x y width height>, comments and the XML
// declaration; path data with M L H V C S Q T Z (either case; no arcs). Colours in the SVG are
// ignored: the text's colour is the overlay's. Counts are bounded (kMaxSvgBytes, kMaxElements,
// kMaxPathNumbers); anything else is refused (nullopt), never guessed at.
//
// Geometry: dvisvgm's user unit is the big point bp (1/72 in) with the DVI origin at (0, 0), y
// down; the page is one box shipped out at that origin, so its baseline is at y = height (the
// box's height, in TeX points pt = 1/72.27 in). The paths are kept in pt, relative to the left end
// of the baseline, y down: x_pt = x_bp · 72.27/72, y_pt = y_bp · 72.27/72 − height. LaTeX's text
// is 10 pt, so a text drawn at font size s px is scaled by s / 10 px per pt (an em of 10 pt
// becomes s px, as an em of the overlay's font is s px).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

typedef struct _cairo cairo_t;

namespace ndr {

inline constexpr std::size_t kMaxSvgBytes = 4u << 20;
inline constexpr std::size_t kMaxElements = 20000;
inline constexpr std::size_t kMaxPathNumbers = 400000;

struct LatexPaths {
  double width = 0, height = 0, depth = 0;  // the TeX box, pt: advance, above and below baseline
  enum Verb : std::uint8_t { kMove, kLine, kCurve, kClose };
  std::vector<Verb> verbs;
  std::vector<double> points;  // x, y pairs: 1 for kMove and kLine, 3 for kCurve, 0 for kClose
  double ink_x0 = 0, ink_y0 = 0, ink_x1 = 0, ink_y1 = 0;  // the points' bounds, pt

  bool empty() const { return verbs.empty(); }
};

// The paths of a dvisvgm page `svg` whose box is width × (height + depth) pt; nullopt when the
// SVG is not what the parser accepts.
std::optional<LatexPaths> parse_latex_svg(std::string_view svg, double width, double height,
                                          double depth);

// The paths on `cr` (appended to its current path) with the baseline's left end at (x, y) px and
// the text at `size` px.
void append_latex_paths(cairo_t* cr, const LatexPaths& paths, double x, double y, double size);

}  // namespace ndr
