#pragma once
// Overlay: the text and legends drawn over a frame (scene key "overlay" and an object's "labels";
// scenes/README.md): a title, a frame counter, an n-D axis glyph, a legend, a colour bar, and
// labels that follow chosen vertices. Built and checked by the scene builder (overlay_builder.h),
// laid out per frame by overlay/overlay_layout.h, drawn by the rasteriser and the vector writer
// from the same marks.
//
// Sizes are pixels of the 1× picture; `pixel_scale` (render --pixel-scale K) multiplies every one
// of them when the frame is laid out, so the K× picture is the 1× one scaled up. Text is checked
// UTF-8 without control characters (scene/overlay_text.h); it is only ever drawn, never read as
// markup or a format.

#include <ndrender/core/error.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

// The nine places an item can sit: corners, the middles of the sides, the centre.
enum class Anchor {
  kTopLeft,
  kTop,
  kTopRight,
  kLeft,
  kCenter,
  kRight,
  kBottomLeft,
  kBottom,
  kBottomRight
};

struct OverlayPlacement {
  Anchor anchor = Anchor::kTopLeft;
  float dx = 0, dy = 0;  // px, added to the anchored position (x right, y down)
  float size = 0;        // font size px; 0: the overlay's
  float z = 0;           // drawing order among the overlay's items: higher is drawn later
};

// One piece of the counter's format: literal text, or a value.
struct CounterPiece {
  enum Kind { kText, kFrame, kFrames, kTime } kind = kText;
  std::string text;
};

struct OverlayTitle {
  OverlayPlacement place{Anchor::kTop};
  std::string text;
};

struct OverlayCounter {
  OverlayPlacement place{Anchor::kBottomRight};
  std::vector<CounterPiece> pieces;
};

struct OverlayAxes {
  OverlayPlacement place{Anchor::kBottomLeft};
  float length = 0;                // px of the longest projected axis; 0: 3 × the font size
  int object = 0;                  // whose frame's axes (the first object's)
  std::vector<std::string> names;  // one per axis, e.g. "x₀", "x₁", …
};

struct OverlayLegend {
  OverlayPlacement place{Anchor::kTopRight};
  bool best = false;  // "position": "best": the corner that covers the fewest vertices and edges
  int columns = 1;    // filled column by column
  // Indices into legend_entries() (overlay_builder.h) in the order drawn: "order"'s entries
  // first, then the others in their usual order.
  std::vector<int> order;
};

struct OverlayColorBar {
  OverlayPlacement place{Anchor::kRight};
  float length = 0;  // px; 0: 40 % of the picture's height
  int object = 0;    // the object whose numeric color_by it explains
  std::string label;
};

// A text of the scene that LaTeX typesets (scene/latex_text.h), and the key it came from.
struct LatexSource {
  std::string text;  // as written; a counter's format still holds its {…} fields
  SourceLocation where;
  std::string what;      // "the label", for messages
  bool counter = false;  // the counter's format: typeset per frame, with its fields filled in
};

struct Overlay {
  float font_size = 0;  // px; 0: max(11, min(width, height) / 36)
  bool color_given = false;
  float r = 0, g = 0, b = 0;  // linear light; default: light on a dark background, dark on light
  float margin = 0;           // px from the picture's edges; 0: 0.75 × the font size
  float pixel_scale = 1;      // render --pixel-scale
  std::optional<OverlayTitle> title;
  std::optional<OverlayCounter> counter;
  std::optional<OverlayAxes> axes;
  std::optional<OverlayLegend> legend;
  std::optional<OverlayColorBar> color_bar;
  bool fixed_labels = false;  // "label_placement": "fixed": every label up and right of its dot
  // "latex": text with $…$ is typeset by LaTeX (false: dollars are plain text); the preamble's
  // lines; every such text of the scene, checked (scene/latex_sources.h).
  bool latex = true;
  std::string latex_preamble;
  std::vector<LatexSource> latex_texts;
  std::string font;  // "font": the family of all text; empty: DejaVu Sans (overlay/text_font.h)
  SourceLocation font_where;

  bool has_items() const { return title || counter || axes || legend || color_bar; }
};

// A label that follows vertex `vertex` of its object: placed automatically
// (overlay/label_placement.h), or, when it gives an anchor or an offset, on the `side` of its
// dot that its anchor names, moved by (dx, dy) px.
struct VertexLabel {
  std::uint32_t vertex = 0;
  std::string text;
  bool fixed = false;
  Anchor side = Anchor::kTopRight;
  float dx = 0, dy = 0;
  float z = 0;
};

// An arrow of an object: a vector from `from` to `to` (n-D, in the object's coordinates, posed
// with it), drawn through the projection chain as a shaft and a head of a fixed pixel size
// (overlay/arrow_marks.h), with an optional label at its tip.
struct ObjectArrow {
  std::vector<double> from, to;
  bool color_given = false;
  float r = 0, g = 0, b = 0;  // linear light; default: the overlay's text colour
  float width = 1.5f;         // px
  std::string label;
  float z = 0;
};

}  // namespace ndr
