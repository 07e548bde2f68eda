#pragma once
// PNG's row filters (PNG specification §9.2, "Filter method 0"), and the adaptive choice of one
// per row.
//
// A filter replaces each byte x of a scanline by its difference to a prediction from bytes already
// decoded: a, the byte of the pixel to the left; b, the byte above; c, the byte above the left
// one (each 0 outside the image):
//   None    x                 Sub   x − a             Up     x − b
//   Average x − ⌊(a + b)/2⌋   Paeth x − PaethPredictor(a, b, c)
// all modulo 256. The filter's type goes in the scanline's first byte. Encoding reads raw bytes
// only, so each byte's prediction is independent of the others: Paeth runs 16 bytes at a time
// with SSE2 (part of x86-64), the same bytes as the specification's formula.
//
// The adaptive choice is libpng's and Pillow's heuristic (PNG specification §12.8): the filter
// whose output has the least sum of absolute values, each byte read as signed (−128…127). It
// favours small residuals, which Huffman codes well, but not repeats, which matches code: on
// dense line art no filter can give smaller files (encode/png_writer.h's small encoder tries both).

#include <cstddef>
#include <cstdint>

namespace ndr {

enum class PngFilterType : std::uint8_t { kNone = 0, kSub = 1, kUp = 2, kAverage = 3, kPaeth = 4 };

// Writes the filter byte and the n filtered bytes of `row` to out[0 … n]. `above` is the previous
// scanline's raw bytes, or nullptr for the first; bpp is the bytes per pixel (1 to 8).
void filter_row(PngFilterType type, const std::uint8_t* row, const std::uint8_t* above,
                std::size_t n, std::size_t bpp, std::uint8_t* out);

// The heuristic's filter for `row`, written as filter_row does. The five sums are taken in one
// pass, 16 bytes at a time with SSE2; 16 bytes equal to their three neighbours (a flat
// background) add to None's sum only.
PngFilterType filter_row_adaptive(const std::uint8_t* row, const std::uint8_t* above, std::size_t n,
                                  std::size_t bpp, std::uint8_t* out);

}  // namespace ndr
