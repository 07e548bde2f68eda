#pragma once
// PngDeflate: the project's own encoder of a PNG's image data as a zlib stream (RFC 1950 around
// RFC 1951 deflate), made for what ndrender writes: line art, a flat background with strokes.
//
// zlib's level 1 hashes every byte and follows a hash chain to look for a match anywhere in the
// last 32 KiB. A frame of line art repeats itself mostly in two ways, so this encoder looks for
// those two matches first, 16 bytes at a time with SSE2:
//   - the pixel to the left (distance = bytes per pixel): a run of one colour inside a row, the
//     background between strokes, the inside of a wide stroke; after a row filter
//     (encode/png_row_filter.h), the runs of zero residuals;
//   - the row above (distance = bytes per row, filter byte included): the background rows above,
//     below and between the strokes, which are the same as the row before.
// At each byte it takes the longer of the two (at least 3 bytes, at most 258: RFC 1951 §3.2.5).
// A match is measured 8 bytes at a time, so a background row costs about one comparison per 8
// bytes. Only where neither source gives a match (a literal, in the strokes), and with `search`,
// it looks up the last position whose next 4 bytes had the same hash (one entry per hash, 2^15
// of them, anywhere in the last 32 KiB): the same anti-aliased pattern of a stroke repeated along
// it, on a parallel edge, or shifted by a pixel from the row above. Such a match is kept from 5
// equal bytes on; every position looked at is recorded. The per-byte cost of a general search
// (hash, look-up, insert) is so paid only where the bytes are literals anyway, and not at all in a
// row that follows a dense one (more than 1/8 of its bytes literals), where the look-ups would
// cost as much as the rest of the encoding and find few matches worth their bits.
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
  // row_bytes: one scanline, filter byte included (> 0); pixel_bytes: 1 to 8; search: also the
  // hashed matches. Writes the zlib header to out().
  PngDeflate(std::size_t row_bytes, int pixel_bytes, bool search = true);

  // Room for the next scanline, row_bytes of them: fill it, then call add_row(). The encoder keeps
  // the last 32 KiB of scanlines it was given.
  std::uint8_t* next_row();
  void add_row();
  // The same with a copy of `row`.
  void add_row(const std::uint8_t* row);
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
  void add_literal(std::uint8_t b) {
    tokens_.push_back(b);
    ++literal_counts_[b];
  }
  void add_match(std::size_t length, std::size_t distance, int distance_symbol);
  std::size_t hashed_match(const std::uint8_t* s, std::size_t at, std::size_t max,
                           std::size_t& distance);

  std::size_t row_bytes_;
  int pixel_bytes_;
  bool up_allowed_;  // the row above is within deflate's 32 KiB window
  bool search_;
  std::size_t literals_in_row_ = 0;
  std::uint32_t adler_ = 1;

  // A token: a literal byte (< 256), or a match: distance << 16 | length.
  std::vector<std::uint32_t> tokens_;
  std::array<std::uint32_t, 286> literal_counts_{};  // literals, end of block, length symbols
  std::array<std::uint32_t, 30> distance_counts_{};
  int left_symbol_ = 0, up_symbol_ = 0;  // the distance symbols of the two fixed sources

  // The rows given, back to back, from the stream position history_start_ on: at least the last
  // 32 KiB (or the whole stream) before the row being encoded. The hash table holds stream
  // positions modulo 2^32; a position is used only if it is within the window and the history,
  // and its bytes are compared, so a stale entry costs a comparison and nothing else.
  std::unique_ptr<std::uint8_t[]> history_;
  std::size_t history_size_ = 0, history_capacity_ = 0;
  std::uint64_t history_start_ = 0;
  std::unique_ptr<std::uint32_t[]> hash_;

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
