// libFuzzer: the line-art deflate encoder (encode/png_deflate.h) on any rows, checked against
// zlib's inflate. The first byte picks the bytes per pixel (1 to 8), the next two the row length
// (1 to 65 536 bytes, so rows past deflate's 32 KiB window too); the rest, cut into rows of that
// length, is encoded, and zlib must inflate the stream (header, blocks, Adler-32) to exactly those
// rows. Anything else is a bug (abort).
#include <ndrender/encode/png_deflate.h>
#include <zlib.h>

#include <cstring>
#include <vector>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const int pixel_bytes = 1 + data[0] % 8;
  const std::size_t row_bytes = 1 + (std::size_t(data[1]) | std::size_t(data[2]) << 8);
  data += 3;
  size -= 3;
  const std::size_t rows = size / row_bytes;
  ndr::PngDeflate deflate(row_bytes, pixel_bytes);
  std::vector<std::uint8_t> stream;
  for (std::size_t y = 0; y < rows; ++y) {
    deflate.add_row(data + y * row_bytes);
    stream.insert(stream.end(), deflate.data(), deflate.data() + deflate.size());
    deflate.take(deflate.size());
  }
  deflate.finish();
  stream.insert(stream.end(), deflate.data(), deflate.data() + deflate.size());
  std::vector<std::uint8_t> back(rows * row_bytes + 1);
  uLongf back_size = back.size();
  ndr::fuzz::require(uncompress(back.data(), &back_size, stream.data(), uLong(stream.size())) ==
                     Z_OK);
  ndr::fuzz::require(back_size == rows * row_bytes);
  ndr::fuzz::require(back_size == 0 || std::memcmp(back.data(), data, back_size) == 0);
  return 0;
}
