#pragma once
// EdgePiece: a part of an edge's image that the draw list stores and draws as one stroke. An edge
// is drawn in pieces when it is dashed (edge_dash, or hidden: dashed), when it is split where it
// passes behind faces (hidden lines, hidden_lines.h), or when it is drawn as a curve of short
// strokes. The pieces of one edge follow one another along it, and each knows its `phase`: the
// arc length, in pixels of the final image, along the edge's drawn image from its first drawn
// point to the piece's start. A dash pattern therefore continues from piece to piece, along a
// straight edge split by hidden lines as along a subdivided curve.
//
// Dashes. A pattern [on, off] of period p = on + off draws the parts of an edge whose arc length
// s satisfies (s mod p) < on: dash k covers s ∈ [k·p, k·p + on]. Each dash is a stroke with round
// caps, so a dash of length 0 is a dot (a piece holds the dots in [s₀, s₁) of its arc lengths, so
// a dot where two pieces meet is drawn once), as SVG and PDF draw their dash arrays (the vector
// writer writes the undashed pieces with the pattern and the phase as dash offset instead, and the
// formats restart the pattern there). Only the part of a piece inside `clip` (the picture grown
// by the stroke's reach) is cut into dashes, so an edge clipped at a near plane far outside the
// picture costs nothing; a period under kMinDashPeriod pixels is drawn solid (its dashes would
// merge into a line anyway).

#include <ndrender/projection/frame_geometry.h>
#include <ndrender/scene/scene.h>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace ndr {

struct EdgePiece {
  PixelPoint a, b;         // pixels, with their depths
  float phase = 0;         // arc length (pixels) along the edge from its first drawn point to a
  std::uint32_t item = 0;  // the edge's draw item (its object, colour and profile)
  bool hidden = false;     // behind a face in front of it (hidden_lines.h)
};

// A rectangle of the picture in pixels, x0 ≤ x ≤ x1, y0 ≤ y ≤ y1.
struct PixelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

inline constexpr float kMinDashPeriod = 1.0f;

// The point at parameter t of the piece (0: a, 1: b), depth included.
PixelPoint piece_point(const EdgePiece& piece, double t);
// The piece's length in pixels.
double piece_length(const EdgePiece& piece);

// Appends `piece` cut at the sorted, disjoint parameter intervals `hidden` (each within [0, 1]):
// the parts inside them with hidden = true, the others as they were; each with its phase.
// Parts shorter than 10⁻⁶ of the piece are dropped.
void split_at_intervals(const EdgePiece& piece, std::span<const std::pair<double, double>> hidden,
                        std::vector<EdgePiece>& out);

// Appends the dashes of `piece` under `pattern` (dashed()) that lie inside `clip`, each with its
// own phase; the whole part inside `clip` when the period is under kMinDashPeriod.
void append_dashes(const EdgePiece& piece, const DashPattern& pattern, const PixelBox& clip,
                   std::vector<EdgePiece>& out);

}  // namespace ndr
