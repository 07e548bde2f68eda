#pragma once
// PngWriter: the project's own PNG encoder for frames and other 8- and 16-bit pictures (grey,
// grey + alpha, RGB or RGBA), streamed row by row into an AtomicFile (core/atomic_file.h: every
// write checked, renamed into place only by the caller's commit).
//
// What it writes, in this order (the same chunks OpenImageIO 2.4's PNG writer wrote for our
// frames, so a file reads back with the same metadata):
//   IHDR; gAMA 1/2.2 (45455), sRGB (intent 3), cHRM (the sRGB primaries and D65), as libpng's
//   png_set_sRGB_gAMA_and_cHRM writes them; oFFs 0, 0; pHYs when a resolution is asked for
//   (whole pixels per metre, so 300 dpi is 11811/m); tEXt "oiio:ColorSpace" = "sRGB"; the image
//   data in IDAT chunks of at most kIdatBytes; IEND.
//
// Compression: by default the rows get the filters of the adaptive heuristic (the least sum of
// absolute residuals: encode/png_row_filter.h, as libpng and Pillow choose; evaluated on every
// fourth row and on rows equal to the one above, the rows between keeping the last choice), and
// the filtered rows go through the project's line-art encoder (encode/png_deflate.h: matches with
// the pixel to the left and the row above, hashed matches where those fail, dynamic Huffman
// blocks). The small encoder (encode/png_small_encoder.h: the unfiltered or the adaptively filtered
// picture, the smaller one through libdeflate's level 10) is `--png-compression small`. zlib, with
// any level, strategy and filter, is what the benchmark and the tests compare against: level 1
// without a filter is OpenImageIO's setting for our frames, level 6 with the adaptive filters is
// Pillow's and libpng's default. tests/bench/bench_png.cpp measures them on the same frames in one
// run, for time and file size (the README's "PNG frames" has the table).

#include <ndrender/core/atomic_file.h>
#include <ndrender/encode/png_deflate.h>
#include <ndrender/encode/png_row_filter.h>
#include <ndrender/encode/png_small_encoder.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace ndr {

// How the image data is compressed. The defaults are the chosen settings; the benchmark sets
// others to compare.
enum class PngEncoder { kLineArt, kSmall, kZlib };
// The row filters of zlib and the line-art encoder: the same on every row (Paeth: Sub on the
// first row, which has none above), or each row's own by the adaptive heuristic
// (encode/png_row_filter.h).
enum class PngFilter { kNone, kSub, kUp, kPaeth, kAdaptive };
struct PngCompression {
  PngEncoder encoder = PngEncoder::kLineArt;
  // zlib's and the line-art encoder's (the small encoder chooses its own):
  PngFilter filter = PngFilter::kAdaptive;
  int level = 1;                      // zlib level
  int strategy = Z_DEFAULT_STRATEGY;  // Z_RLE, Z_DEFAULT_STRATEGY, …
  bool search = true;                 // the line-art encoder's hashed matches
};

struct PngFormat {
  int width = 0, height = 0;
  int channels = 3;  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bits = 8;      // 8 or 16
  double dpi = 0;    // > 0: recorded in pHYs
  PngCompression compression;
};

class PngWriter {
 public:
  static constexpr std::size_t kIdatBytes = 256 * 1024;
  static constexpr int kChooseEvery = 4;  // see filtered_row()

  // Writes the signature and the header chunks. Throws OutputError naming the file on a failed
  // write, InputError for a format it cannot write (NDR_DCHECKed callers never pass one).
  PngWriter(AtomicFile& file, const PngFormat& format);
  ~PngWriter();
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  // The next row's samples, width × channels of them, 1 or 2 bytes each (16-bit samples
  // big-endian, as PNG stores them); fill it, then call write_row(). Rows go top to bottom.
  std::uint8_t* row() { return row_.data() + 1; }
  void write_row();
  // After the last row: the rest of the data, then IEND. Does not commit the file.
  void finish();

 private:
  const std::uint8_t* filtered_row(std::uint8_t* out);
  void deflate_row(int flush);
  void write_full_idat_chunks(bool all);
  void chunk(const char* type, const std::uint8_t* data, std::size_t size);

  AtomicFile& file_;
  PngFormat format_;
  std::size_t row_bytes_ = 0;
  int pixel_bytes_ = 0;
  int rows_written_ = 0;
  std::vector<std::uint8_t> row_;       // filter byte + raw samples
  std::vector<std::uint8_t> previous_;  // the row before, filter byte first (for the filters)
  std::vector<std::uint8_t> filtered_;  // filter byte + filtered samples
  std::vector<std::uint8_t> out_;       // deflate output, flushed as IDAT chunks
  z_stream zs_{};
  bool zs_open_ = false;
  std::unique_ptr<PngDeflate> line_art_;
  PngFilterType last_filter_ = PngFilterType::kNone;
  std::unique_ptr<PngSmallEncoder> small_;
};

// A whole 8-bit picture at once: `pixels` holds width × height × channels bytes, rows top to
// bottom. Written atomically to `target`; throws OutputError naming it.
void write_png_file(const std::filesystem::path& target, const PngFormat& format,
                    const std::uint8_t* pixels);

}  // namespace ndr
