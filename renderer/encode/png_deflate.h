#pragma once
// PngDeflate: the project's own encoder of a PNG's image data as a zlib stream (RFC 1950 around
// RFC 1951 deflate), made for what ndrender writes: line art, a flat background with strokes,
// translucent faces and dots, filtered by PngWriter with PNG's Paeth filter.
//
// Matches (RFC 1951 §3.2.5: 3 to 258 bytes, at most 32 KiB back) are looked for among:
//   - the pixel to the left (distance = bytes per pixel) and the row above (distance = bytes per
//     row, filter byte included): runs of one colour or of zero residuals, rows like the one
//     before; tried first, as the shortest distances cost the fewest bits;
//   - the earlier positions with the same next 4 bytes, followed along a hash chain (at most
//     kChainDepth of them, the search stopping at a match of kNiceMatch): an anti-aliased stroke
//     repeats a row up and a pixel or a few to the side, a dot or a face's edge where it was drawn
//     before.
// with zlib's lazy evaluation (a match at i is taken only if the one at i + 1 is no longer) and
// no 3-byte match farther than 4 KiB. A match does not run past the end of its row (each row is
// searched as it arrives). The encoder keeps the last 32 KiB and the current row in its window.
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

  // The next scanline, row_bytes of them (the encoder copies it into its window).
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
  struct Match {
    std::size_t length = 0, distance = 0;
  };
  void emit_block(bool final);
  std::uint8_t* reserve(std::size_t n);  // room for n more bytes at data() + size()
  void push_byte(std::uint8_t b) { *reserve(1) = b, ++out_size_; }
  void slide();
  // The longest match for window position i (not past `end`), or length 0; `key` is the 4 bytes
  // at i, `chain` the latest earlier position with their hash (−1: none).
  Match longest_match(std::size_t i, std::size_t end, std::uint32_t key, std::int32_t chain);
  void insert(std::size_t i);  // hashes position i
  void push_literal(std::uint8_t b);
  void push_match(const Match& m);

  std::size_t row_bytes_;
  int pixel_bytes_;
  bool up_allowed_;  // the row above is within deflate's 32 KiB window
  std::uint32_t adler_ = 1;

  // A token: a literal byte (< 256), or a match: 1 << 31 | length << 16 | (distance − 1).
  std::vector<std::uint32_t> tokens_;
  std::array<std::uint32_t, 286> literal_counts_{};  // literals, end of block, length symbols
  std::array<std::uint32_t, 30> distance_counts_{};

  // The window: the stream's last bytes, fill_ of them; chain_[i] is the previous window position
  // with the same hash as i (−1: none), head_[h] the latest one with hash h.
  std::unique_ptr<std::uint8_t[]> window_;
  std::unique_ptr<std::int32_t[]> chain_;
  std::unique_ptr<std::int32_t[]> head_;
  std::size_t window_capacity_ = 0, fill_ = 0;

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
