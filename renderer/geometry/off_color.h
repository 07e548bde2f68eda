#pragma once
// OffColor: one colour in an OFF file (geometry/off_reader.h), written as 3 or 4 numbers r g b [a]
// after a vertex's coordinates (Geomview's COFF), a face's indices or an edge line's two indices.
//
// Two scales, told apart by the colour itself (Geomview writes both):
//   - any component > 1:  all components are integers 0 … 255, and c = value / 255;
//   - otherwise:          all components are numbers in [0, 1], and c = value.
// Anything else (a negative number, one above 255, a fraction in a colour on the 0 … 255 scale,
// NaN, infinity, text) is an InputError at that component. The alpha is read and checked like the
// others, then dropped: the opacity of what is drawn comes from the scene's style.
//
// The components are sRGB, as written; the scene converts them to linear light (core/srgb.h).

#include <ndrender/geometry/token_lines.h>

#include <cstddef>
#include <string>

namespace ndr {

struct OffColor {
  double r = 0, g = 0, b = 0;  // sRGB, 0 … 1
};

// Reads row.tokens[first], …, row.tokens[first + count − 1] (count 3 or 4) as one colour. `file`
// names the text in messages: "file:line:col: …".
OffColor parse_off_color(const TokenLine& row, std::size_t first, std::size_t count,
                         const std::string& file);

}  // namespace ndr
