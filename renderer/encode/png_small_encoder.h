#pragma once
// PngSmallEncoder: the image data of `--png-compression small`, made for the smallest file at a
// few times the default encoder's time.
//
// PNG's row filters (encode/png_row_filter.h) help pictures of smooth tones and anti-aliased
// strokes, where a pixel is near its neighbours' prediction, and hurt dense line art, where whole
// runs of pixels repeat from elsewhere in the picture and a filter turns those repeats into
// different residuals. So the encoder keeps two versions of the picture, every row unfiltered
// and every row with the adaptive filter, and compresses both with libdeflate at level
// kProbeLevel (fast); the smaller one is then compressed again at kLevel (libdeflate's
// near-optimal parsing) into the zlib stream. The whole picture is held twice, filter bytes
// included, plus the compressed output: about 2.1 × width × height × bytes per pixel (6.3 bytes a
// pixel for 8-bit RGB, beside the framebuffer's 16).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ndr {

class PngSmallEncoder {
 public:
  static constexpr int kProbeLevel = 6;
  static constexpr int kLevel = 10;

  // row_bytes: one scanline's samples, filter byte excluded; pixel_bytes: 1 to 8.
  PngSmallEncoder(std::size_t row_bytes, std::size_t pixel_bytes, std::size_t rows);

  // The next scanline's row_bytes samples.
  void add_row(const std::uint8_t* row);
  // After the last row: the zlib stream of the smaller candidate. Throws std::runtime_error if
  // libdeflate cannot start (out of memory); the caller names the file.
  std::vector<std::uint8_t> finish();
  // After finish(): true if the rows were written with the adaptive filters.
  bool filtered() const { return filtered_; }

 private:
  std::size_t row_bytes_, pixel_bytes_;
  std::vector<std::uint8_t> plain_;     // every row with filter byte 0
  std::vector<std::uint8_t> adaptive_;  // every row filtered by filter_row_adaptive
  std::size_t rows_ = 0;
  bool filtered_ = false;
};

}  // namespace ndr
