#pragma once
// OffReader: polytopes in the n-D OFF format that Stella4D, Miratope and Geomview exchange.
//
//   4OFF                      header: "OFF" (3-D), "<n>OFF" (n-D, e.g. 4OFF), or "nOFF" with n on
//   # Vertices Faces Edges    the next line. '#' starts a comment anywhere.
//   16 24 32 8                counts: vertices, faces (2-faces), edges, then higher elements
//   x y z w                   one vertex a line, exactly n coordinates
//   4 0 1 3 2                 one face a line: k, then k vertex indices (0-based) in cyclic order;
//   …                         extra numbers after them (a colour) are ignored
//   6 0 1 2 3 4 5             cells and higher elements, "k i₁ … i_k" (indices into the rank
//   …                         below), up to their declared counts: a file may list fewer; the
//                             cells (face indices) go into mesh.cells, the higher ranks are
//                             only checked
//
// Anything after the declared data is an error. Every count is checked before anything is
// allocated for it: against the scene limits (geometry/mesh_file_limits.h) and against what the
// rest of the file can hold (a vertex line holds n numbers of at least one byte, a face line at
// least three), and a face's size against the indices on its line.
//
// Edges: OFF files usually do not list edges (the edge count is informative only), so they are the
// sides of the faces, without duplicates, in order of first appearance. A file with zero faces
// and a non-zero edge count may list its edges instead, one a line, as "2 a b" (this project's
// extension, which write_off() uses for meshes that have no faces).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "geometry/wire_mesh.h"

namespace ndr {

// The faces are mesh.faces (every face line, 2-gons included, so that cell lines index them), the
// cells mesh.cells (the cell lines the file lists).
struct OffPolytope {
  WireMesh mesh;  // n×V vertices; edges from the faces (or the edge list); faces; cells
};

// `file` names the text in messages. Throws InputError("file:line:col: …") on any malformed part.
OffPolytope parse_off(const std::string& text, const std::string& file);
// Reads and parses a file; `where` is the place that named it (for a missing file).
OffPolytope read_off(const std::filesystem::path& path, const SourceLocation& where = {});

// The polytope as n-D OFF text ("<n>OFF" header, coordinates to full double precision), with its
// cells when it has faces and cells and n ≥ 4. With no faces, the edges are listed as "2 a b"
// lines.
std::string format_off(const OffPolytope& polytope);

}  // namespace ndr
