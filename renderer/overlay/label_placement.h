#pragma once
// label_placement: where each vertex label (and each arrow's label) goes, and where the axis
// glyph's labels go, so that no two labels overlap.
//
// Vertex labels (point-feature label placement, as in Christensen, Marks & Shieber, "An
// empirical study of algorithms for point-feature label placement", ACM TOG 14(3), 1995): each
// label has 8 candidate positions around its dot, tried in the priority order
//     top-right, top-left, bottom-right, bottom-left, right, left, top, bottom
// (the cartographers' order the paper ranks its candidates by). A greedy labeller takes the
// labels one by one in scene order and gives each the candidate of least cost
//     cost = 10⁶ · (labels overlapped) + 10⁵ · (outside the picture) + 10⁴ · (other dots covered)
//            + 10 · (strokes crossed) + rank
// where a box is the text's logical extent (advance × ascent + descent) grown by the halo's reach
// (0.15 × the font size), "labels overlapped" counts the boxes placed before it (and the boxes of
// the other overlay items: legend, title, axis glyph, …), dots are every drawn vertex dot of every
// object but the label's own, strokes every drawn edge and arrow shaft. Ring 0 puts the box a gap
// g from the dot (g = 0.2 s + 0.7 r diagonally, 0.2 s + r beside, above or below; s the label's
// font size, r the dot's radius); when every candidate of a ring overlaps a label, leaves the
// picture or covers a dot, the next ring is tried, 0.5 s farther out, up to ring 5, and the
// least-cost candidate of all rings is taken when no ring has a clean one. A label on ring ≥ 1
// gets a leader line from its dot's rim to the nearest point of its box.
//
// Stability: the placement is a function of the frame alone (no state between frames, so frames
// render the same in any order, on any number of threads, and with --resume). A label leaves its
// preferred (top-right) position only when that position's cost rises above another's: by a
// label, a dot, the picture's edge, or more strokes crossed — so in an animation a label jumps
// only when something moves into or out of its place, not from frame to frame.
//
// Labels with an anchor or an offset are fixed: the box on the anchor's side of the dot (at
// ring 0; "center": centred on the dot), moved by the offset; with "label_placement": "fixed"
// every label is fixed up and to the right. Fixed labels still count as boxes for the labels
// placed after them.
//
// The axis glyph's labels (place_axis_labels): each label's centre is first 0.75 s beyond its
// axis' tip, along the axis; labels are placed longest axis first, and one that would overlap a
// label already placed (or leave the picture) moves outwards along its axis in steps of 0.35 s
// (up to 7 steps), then, if it must, is made smaller (0.85 s, then 0.7 s) and tried again; a
// label that still finds no room takes the first free place on rings of radius 0.5 s, 1 s, …
// around the tip (16 directions each).

#include <ndrender/scene/overlay.h>

#include <functional>
#include <string>
#include <vector>

namespace ndr {

struct LabelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const LabelBox& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

// A text's logical extent at a font size.
struct TextExtent {
  double width = 0, ascent = 0, descent = 0;
  double height() const { return ascent + descent; }
};

// One label's place: the text's origin (the baseline's left end) and its box.
struct LabelPlacement {
  double x = 0, baseline = 0;
  LabelBox box;
  int ring = 0;
  bool leader = false;  // from (lx0, ly0) on the dot's rim to (lx1, ly1) on the box
  double lx0 = 0, ly0 = 0, lx1 = 0, ly1 = 0;
  double size = 0;  // the font size (axis labels may be made smaller)
};

class LabelPlacer {
 public:
  // For a picture width × height px; `cell`: the spatial grid's cell side (about the labels'
  // height).
  LabelPlacer(int width, int height, double cell);

  void add_dot(double x, double y, double radius);
  void add_stroke(double ax, double ay, double bx, double by);
  // A box that no label may overlap (a placed label, another overlay item).
  void add_box(const LabelBox& box);

  struct Label {
    double x = 0, y = 0, radius = 0;  // the dot
    TextExtent extent;
    double size = 0;  // font size
    bool fixed = false;
    Anchor side = Anchor::kTopRight;
    double dx = 0, dy = 0;
  };
  // The label's place (see above); its box is added.
  LabelPlacement place(const Label& label);

  // How many dots, strokes and boxes meet `box`.
  int clutter(const LabelBox& box);

  // The candidate on `side` (ring `ring`) of the label's dot.
  static LabelPlacement candidate(const Label& label, Anchor side, int ring);

 private:
  struct Obstacle {
    enum Kind { kDot, kStroke, kBox } kind = kDot;
    double ax = 0, ay = 0, bx = 0, by = 0, r = 0;
  };
  double cost(const LabelPlacement& p, const Label& label, int rank);
  void add(const Obstacle& o, double x0, double y0, double x1, double y1);
  template <class Fn>
  void each_near(const LabelBox& box, Fn&& fn);
  int cell_x(double x) const;
  int cell_y(double y) const;

  int width_, height_;
  double cell_;
  int nx_, ny_;
  std::vector<Obstacle> obstacles_;
  std::vector<std::vector<int>> cells_;
  std::vector<unsigned> stamp_;
  unsigned now_ = 0;
};

// The axis glyph's labels: label i's axis tip (tx, ty) and unit direction (ux, uy) in pixels,
// its text, and its length (longest placed first). `measure` gives a text's extent at a size.
struct AxisLabel {
  double tx = 0, ty = 0, ux = 0, uy = 1, length = 0;
  std::string text;
};
std::vector<LabelPlacement> place_axis_labels(
    const std::vector<AxisLabel>& labels, double size, int width, int height,
    const std::function<TextExtent(const std::string&, double)>& measure);

}  // namespace ndr
