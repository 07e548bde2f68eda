#pragma once
// PngDeflate: the project's own encoder of a PNG's image data as a zlib stream (RFC 1950 around
// RFC 1951 deflate), made for what ndrender writes: line art, a flat background with strokes.
//
// zlib's level 1 hashes every byte and follows a hash chain to look for a match anywhere in the
// last 32 KiB. A frame of line art repeats itself in two ways only, so this encoder looks for
// those two matches and nothing else:
//   - the pixel to the left (distance = bytes per pixel): a run of one colour inside a row, the
//     background between strokes, the inside of a wide stroke;
//   - the row above (distance = bytes per row, filter byte included): the background rows above,
//     below and between the strokes, which are the same as the row before.
// At each byte it takes the longer of the two (at least 3 bytes, at most 258: RFC 1951 §3.2.5),
// else the byte is a literal. A match is measured 8 bytes at a time, so a background row costs
// about one comparison per 8 bytes. Every byte of a row is the filter byte 0 (no filter) or a
// sample: row filters would break the runs this encoder looks for.
//
// Tokens (literals and matches) are gathered for a block of rows; each block is written as a
// dynamic-Huffman block (RFC 1951 §3.2.7) whose codes are built from that block's counts, limited
// to 15 bits (7 for the code-length code). The stream ends with the Adler-32 of the raw rows.
// Output is exact: inflating it gives the rows back (tests/encode/png_deflate_test.cpp, against
// zlib's inflate), and a PNG holding it reads back through libpng bit-exact.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ndr {

class PngDeflate {
 public:
  // row_bytes: one scanline, filter byte included (> 0); pixel_bytes: 1 to 8. Writes the zlib
  // header to out().
  PngDeflate(std::size_t row_bytes, int pixel_bytes);

  // The next scanline, row_bytes of them. `above` is the scanline passed before (nullptr for the
  // first); the encoder does not keep a copy, so the caller keeps it alive until this returns.
  void add_row(const std::uint8_t* row, const std::uint8_t* above);
  // After the last row: the last block, the padding to a byte and the Adler-32 checksum.
  void finish();

  ~PngDeflate();
  PngDeflate(const PngDeflate&) = delete;
  PngDeflate& operator=(const PngDeflate&) = delete;

  // The compressed bytes written so far and not yet taken.
  const std::uint8_t* data() const { return out_.get(); }
  std::size_t size() const { return out_size_; }
  // Drops the first n bytes (the caller has written them out).
  void take(std::size_t n);

 private:
  struct Code {
    std::uint16_t bits = 0;  // already bit-reversed: deflate sends Huffman codes MSB first
    std::uint8_t length = 0;
  };
  void emit_block(bool final);
  std::uint8_t* reserve(std::size_t n);  // room for n more bytes at data() + size()
  void push_byte(std::uint8_t b) { *reserve(1) = b, ++out_size_; }

  std::size_t row_bytes_;
  int pixel_bytes_;
  bool up_allowed_;  // the row above is within deflate's 32 KiB window
  std::uint32_t adler_ = 1;

  // A token: a literal byte (< 256), or a match: (kind + 1) << 16 | length, kind 0 the pixel to
  // the left, kind 1 the row above.
  std::vector<std::uint32_t> tokens_;
  std::array<std::uint32_t, 286> literal_counts_{};  // literals, end of block, length symbols
  std::array<std::uint32_t, 30> distance_counts_{};
  int distance_symbol_[2] = {0, 0};  // per match kind
  int distance_extra_bits_[2] = {0, 0};
  int distance_extra_[2] = {0, 0};

  // Not a std::vector: a block is written into room reserved for its worst case, which a vector
  // would zero first. The token and output buffers of a thread's last encoder are kept for its
  // next one (each thread writes its frames one after another), so a frame does not fault in
  // fresh pages.
  std::unique_ptr<std::uint8_t[]> out_;
  std::size_t out_size_ = 0, out_capacity_ = 0;
  // Bits not yet a whole byte of out_ (deflate fills bytes from the least significant bit).
  std::uint64_t bit_buffer_ = 0;
  int bit_count_ = 0;
};

}  // namespace ndr
