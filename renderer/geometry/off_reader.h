#pragma once
// OffReader: polytopes in the n-D OFF format that Stella4D, Miratope and Geomview exchange.
//
//   4OFF                      header: "OFF" (3-D), "<n>OFF" (n-D, e.g. 4OFF), or "nOFF" with n on
//   # Vertices Faces Edges    the next line, each optionally after Geomview's "C" (COFF, C4OFF,
//   16 24 32 8                CnOFF). '#' starts a comment anywhere. Counts: vertices, faces
//   x y z w [r g b [a]]       (2-faces), edges, then higher elements. One vertex a line: exactly n
//   …                         coordinates, then optionally a colour (3 or 4 numbers)
//   4 0 1 3 2 [r g b [a]]     one face a line: k, then k vertex indices (0-based) in cyclic order,
//   …                         then optionally a colour (3 or 4 numbers), or 1 number: a Geomview
//                             colour-map index, ignored (the map is not in the file)
//   6 0 1 2 3 4 5             cells and higher elements, "k i₁ … i_k" (indices into the rank
//   …                         below), up to their declared counts: a file may list fewer; the
//                             cells (face indices) go into mesh.cells, the higher ranks are
//                             only checked (numbers after their indices are ignored)
//
// Anything after the declared data is an error. Every count is checked before anything is
// allocated for it: against the scene limits (geometry/mesh_file_limits.h) and against what the
// rest of the file can hold (a vertex line holds n numbers of at least one byte, a face line at
// least three), and a face's size against the indices on its line.
//
// Edges: OFF files usually do not list edges (the edge count is informative only), so they are the
// sides of the faces, without duplicates, in order of first appearance. A file with zero faces
// and a non-zero edge count may list its edges instead, one a line, as "2 a b [r g b [a]]" (this
// project's extension, which format_off() uses for meshes that have no faces); a line that repeats
// an edge (or has a = b) adds nothing, and its colour is ignored.
//
// Colours (geometry/off_color.h for the components: 0 … 1, or integers 0 … 255 when any component
// is above 1; the alpha is checked and dropped, as the scene's style sets the opacity):
//  - every vertex, face and edge line may have one or not: 0, 3 or 4 numbers after its
//    coordinates or indices (a face line also 1, the colour-map index). Any other count is an
//    error, at the first of those numbers (1 or 2 of them) or at the fifth (more than 4);
//  - with the "C" header every vertex line must have one (Geomview's COFF); without it a file may
//    colour some vertices and not others;
//  - they are stored per element (OffPolytope), in sRGB as written, an element without a colour as
//    nullopt, and a list is empty when no element of its kind has one.

#include <ndrender/core/error.h>
#include <ndrender/geometry/off_color.h>
#include <ndrender/geometry/wire_mesh.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

// The faces are mesh.faces (every face line, 2-gons included, so that cell lines index them), the
// cells mesh.cells (the cell lines the file lists).
// The colours, each list empty or one entry per element: vertex_colors per vertex, face_colors per
// face line (mesh.faces), edge_colors per mesh.edges entry (only an edge-list file has them).
struct OffPolytope {
  WireMesh mesh;  // n×V vertices; edges from the faces (or the edge list); faces; cells
  std::vector<std::optional<OffColor>> vertex_colors, face_colors, edge_colors;
};

// `file` names the text in messages. Throws InputError("file:line:col: …") on any malformed part.
OffPolytope parse_off(const std::string& text, const std::string& file);
// Reads and parses a file; `where` is the place that named it (for a missing file).
OffPolytope read_off(const std::filesystem::path& path, const SourceLocation& where = {});

// The polytope as n-D OFF text ("<n>OFF" header, coordinates to full double precision), with its
// cells when it has faces and cells and n ≥ 4. With no faces, the edges are listed as "2 a b"
// lines. The colours are not written.
std::string format_off(const OffPolytope& polytope);

}  // namespace ndr
