#pragma once
// VectorFrameWriter: a frame as SVG or PDF line art, drawn by cairo's SVG and PDF surfaces from
// the rasteriser's own draw list (raster/draw_list.h): the same projected strokes
// (round caps; a dot is a stroke of length zero, which a round cap makes a disc), the same
// depth-cued colours and opacity, in the same order (trail dots, then far → near), over the
// background as one rectangle (none when the scene's background_alpha is 0: transparent).
//
// What differs from the raster frame, by design of the formats:
//  - A stroke whose depth cue changes along it by more than kFlatLevels (the shown colour's
//    8-bit levels between its ends) is its own path, painted with a linear gradient along it, so
//    its colour follows the rasteriser's, which interpolates the cue along the edge: stops where
//    the viewer's linear interpolation between them stays within one level of the exact colour
//    (at most kMaxStops). Other strokes have one flat colour, their colour at the midpoint.
//  - Over an opaque background a translucent stroke (opacity, the fade cue) is written opaque,
//    as its colour composited over the background in linear light: viewers blend in
//    sRGB-encoded values, which would make it darker on white and dimmer on black than the
//    rasteriser's. Where such strokes cross, the nearer one covers the farther. Over a
//    background that is not opaque, strokes keep their alpha.
//  - Strokes of the same colour (8-bit sRGB and 8-bit alpha) and width are joined into one path
//    ("M a L b M c L d …"): a stroke joins the newest such path among the last 64 when no path
//    drawn after that one can touch it (their bounding boxes, grown by the strokes' reach, are
//    apart), so the picture is the one the draw order gives. An 8-cube's 1280 strokes become about
//    300 paths (README: sizes per scene). A translucent path (over a transparent background) is
//    painted once where its own strokes cross.
//  - Faces (face_opacity > 0) are filled polygons with one flat colour each (the depth cue at the
//    corners' mean depth), placed among the strokes in painter's order by that mean depth (far
//    to near): a vector file has no per-pixel sort, so where faces cross, the nearer by mean
//    depth covers the other. They keep their alpha even over an opaque background (written
//    opaque they would hide what lies behind them), so viewers blend them in sRGB.
//  - Dashed edges (edge_dash, hidden: dashed) are written as dash arrays: each piece of an edge
//    (raster/edge_pieces.h) is a path with the pattern and, as its dash offset, its phase along
//    the edge, so the dashes fall where the rasteriser draws them (both draw round caps). Pieces
//    join a path only with the same pattern and offset. Hidden lines and culled facets are the
//    draw list's, so they are the same as in the raster frame.
//  - Lit faces (face_shading) have one flat shade each: the face's (flat), or the mean of its
//    corners' (smooth: the formats have no Gouraud fill short of a mesh gradient per face).
//  - Viewers blend and anti-alias in sRGB-encoded values, the rasteriser in linear light; the
//    cross-check (tests/export/vector_crosscheck_test.cpp) compares ink masks, not pixels.
// Units: the SVG's unit is the pixel (width="320px", cairo_svg_surface_set_document_unit); the
// PDF page is width × height points (1 px = 1 pt: at 72 dpi it has the raster frame's size).
// Coordinates are clipped, in double precision, to the picture grown by the stroke's width
// (cairo's fixed-point coordinates cannot hold the far ends of near-plane-clipped edges).
// The PDF's creation date is fixed, so the same frame gives the same bytes.
//
// The file is written atomically (core/atomic_file.h), every write checked, and renamed into place
// only after cairo has finished without error. PDF: cairo's stream callback writes into the
// temporary's descriptor. SVG: cairo's document (which it writes only when it finishes) is kept in
// memory, its group id made independent of how many frames the process drew (cairo numbers its
// surfaces), then written: the same frame gives the same bytes in either format.

#include <ndrender/encode/image_writer.h>
#include <ndrender/raster/draw_list.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

enum class VectorFormat { kSvg, kPdf };

// kSvg for ImageFormat::kSvg, kPdf for kPdf, nullopt for the raster formats.
std::optional<VectorFormat> vector_format(ImageFormat format);

// One path of the vector frame: segments (a dot is a = b) with one colour and width.
struct VectorPath {
  // Straight (not premultiplied) sRGB-encoded colour and alpha, each 0…255.
  unsigned char r = 0, g = 0, b = 0, alpha = 0;
  double width = 1;        // pixels
  DashPattern dash;        // solid unless dashed()
  double dash_offset = 0;  // the pattern's phase at the start of each segment
  struct Segment {
    double ax = 0, ay = 0, bx = 0, by = 0;
  };
  std::vector<Segment> segments;
  // A stroke whose colour changes along it (a depth cue): its one segment is painted with a
  // linear gradient from a to b through these stops (t along the segment, 0…1; colour as above),
  // padded beyond the ends (the round caps take the ends' colours, as in the raster frame).
  struct Stop {
    double t = 0;
    unsigned char r = 0, g = 0, b = 0, alpha = 0;
  };
  std::vector<Stop> gradient;
  // A face instead (segments empty): one closed polygon, filled.
  std::vector<std::pair<double, double>> polygon;
};

// Frame `frame`'s draw list (built into `list`, in depth order) as paths, in drawing order (runs
// of equal colour and width joined).
std::vector<VectorPath> vector_paths(const DrawItems& items, int frame, DrawList& list);

// Draws frame `frame` into `target` as SVG or PDF (`list`: the draw list's storage). Throws
// OutputError naming `target` when the file cannot be written; the target is then untouched.
void write_vector_frame(const DrawItems& items, int frame, DrawList& list,
                        const std::filesystem::path& target, VectorFormat format);

// Whether `path` is a vector frame that was written to the end: a regular file whose last bytes
// are the format's trailer ("</svg>" or "%%EOF"). What `render --resume` trusts for SVG and PDF
// (the atomic write never leaves a partial file under the final name; this catches other
// writers' files).
bool vector_frame_is_complete(const std::filesystem::path& path, VectorFormat format);

}  // namespace ndr
