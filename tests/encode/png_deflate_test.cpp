// The line-art deflate encoder (encode/png_deflate.h) against zlib's inflate: every stream it
// writes must inflate, with zlib checking the Adler-32, to exactly the rows given, whatever the
// rows hold: flat background, runs, noise, rows equal to the one above, every pixel size, rows
// too long for the row-above match, streams of several blocks, and counts skewed enough that an
// unlimited Huffman code would be longer than deflate's 15 bits.
#include <gtest/gtest.h>
#include <ndrender/encode/png_deflate.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace ndr {
namespace {

// Rows of `row_bytes` each (filter byte first, as PngWriter passes them), back to back.
using Rows = std::vector<std::uint8_t>;

std::vector<std::uint8_t> encode(const Rows& rows, std::size_t row_bytes, int pixel_bytes,
                                 bool search = true) {
  PngDeflate deflate(row_bytes, pixel_bytes, search);
  std::vector<std::uint8_t> stream;
  const std::size_t n = rows.size() / row_bytes;
  for (std::size_t y = 0; y < n; ++y) {
    deflate.add_row(rows.data() + y * row_bytes);
    // Take part of the output, as PngWriter takes whole IDAT chunks and leaves the rest.
    const std::size_t half = deflate.size() / 2;
    stream.insert(stream.end(), deflate.data(), deflate.data() + half);
    deflate.take(half);
  }
  deflate.finish();
  stream.insert(stream.end(), deflate.data(), deflate.data() + deflate.size());
  return stream;
}

// zlib's uncompress checks the header, every block and the Adler-32.
void expect_round_trip(const Rows& rows, std::size_t row_bytes, int pixel_bytes,
                       const std::string& what, bool search = true) {
  const std::vector<std::uint8_t> stream = encode(rows, row_bytes, pixel_bytes, search);
  std::vector<std::uint8_t> back(rows.size() + 16);
  uLongf size = back.size();
  const int rc = uncompress(back.data(), &size, stream.data(), uLong(stream.size()));
  ASSERT_EQ(rc, Z_OK) << what << ": zlib refused the stream";
  ASSERT_EQ(size, rows.size()) << what;
  back.resize(size);
  EXPECT_TRUE(back == rows) << what << ": inflated bytes differ";
}

// `height` rows of `width` pixels of `pixel_bytes`, filter byte 0, filled by `fill(x, y, c)`.
template <class Fill>
Rows make_rows(int width, int height, int pixel_bytes, Fill fill) {
  const std::size_t row_bytes = std::size_t(width) * std::size_t(pixel_bytes) + 1;
  Rows rows(row_bytes * std::size_t(height), 0);
  for (int y = 0; y < height; ++y) {
    std::uint8_t* r = rows.data() + std::size_t(y) * row_bytes;
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < pixel_bytes; ++c) {
        r[1 + std::size_t(x) * std::size_t(pixel_bytes) + std::size_t(c)] = fill(x, y, c);
      }
    }
  }
  return rows;
}

TEST(PngDeflate, FlatBackgroundRoundTripsAndIsSmall) {
  const Rows rows = make_rows(1920, 1080, 3, [](int, int, int c) { return std::uint8_t(20 + c); });
  expect_round_trip(rows, 1920 * 3 + 1, 3, "flat 1920x1080");
  // Each row after the first (5 761 bytes, filter byte included) is 23 matches with the row
  // above (22 of 258 bytes), a few bits each: about 8 bytes a row. A bound of 1/500 of the raw 6.2
  // MB (12.4 KB) leaves room for any code choice and still fails an encoder that misses matches
  // (literals cost ≥ 1 bit a byte, 1/8 of the raw size).
  EXPECT_LT(encode(rows, 1920 * 3 + 1, 3).size(), rows.size() / 500);
}

TEST(PngDeflate, LineArtRoundTrips) {
  // Thin antialiased strokes on a background: diagonal lines of varying grey, a wide stroke.
  const Rows rows = make_rows(640, 480, 3, [](int x, int y, int c) {
    if ((x + 2 * y) % 97 < 2) return std::uint8_t(100 + (x * 7 + c) % 150);
    if (x > 300 && x < 340) return std::uint8_t(200 - c);
    return std::uint8_t(c == 2 ? 40 : 10);
  });
  expect_round_trip(rows, 640 * 3 + 1, 3, "strokes 640x480");
}

TEST(PngDeflate, NoiseOfEveryPixelSizeRoundTrips) {
  std::mt19937 rng(7);
  for (int bpp = 1; bpp <= 8; ++bpp) {
    for (const int width : {1, 2, 3, 5, 86, 301}) {
      // Noise with runs: each pixel repeats the one to its left or above some of the time, so
      // matches of every length and both kinds appear, starting anywhere in a pixel.
      std::uniform_int_distribution<int> byte(0, 255), pick(0, 9);
      const int height = 37;
      Rows rows =
          make_rows(width, height, bpp, [&](int, int, int) { return std::uint8_t(byte(rng)); });
      const std::size_t row_bytes = std::size_t(width) * std::size_t(bpp) + 1;
      for (std::size_t i = 1; i < rows.size(); ++i) {
        const int p = pick(rng);
        if (i % row_bytes == 0) continue;  // keep the filter bytes 0
        if (p < 4 && i >= std::size_t(bpp) && (i - std::size_t(bpp)) / row_bytes == i / row_bytes &&
            (i - std::size_t(bpp)) % row_bytes != 0) {
          rows[i] = rows[i - std::size_t(bpp)];
        } else if (p < 7 && i >= row_bytes) {
          rows[i] = rows[i - row_bytes];
        }
      }
      expect_round_trip(
          rows, row_bytes, bpp,
          "noise, " + std::to_string(bpp) + " bytes a pixel, width " + std::to_string(width));
    }
  }
}

TEST(PngDeflate, RowsLongerThanTheWindowRoundTrip) {
  // 16-bit RGBA 4 097 pixels wide: 32 777 bytes a row, beyond deflate's 32 KiB distance, so only
  // the left-pixel match may be used; identical rows must still come back.
  const Rows rows = make_rows(
      4097, 6, 8, [](int x, int, int c) { return std::uint8_t(x / 50 % 2 == 0 ? c : 255 - c); });
  expect_round_trip(rows, 4097 * 8 + 1, 8, "rows of 32 777 bytes");
}

TEST(PngDeflate, ManyBlocksRoundTrip) {
  // 1 MB of plain noise (no matches) is about 16 blocks of 65 536 literals, each with its own
  // codes.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> byte(0, 255);
  const Rows rows = make_rows(1000, 333, 3, [&](int, int, int) { return std::uint8_t(byte(rng)); });
  expect_round_trip(rows, 3001, 3, "noise 1000x333");
}

TEST(PngDeflate, SkewedCountsKeepCodesWithinFifteenBits) {
  // Literal counts in the Fibonacci sequence make the optimal Huffman code a chain: 24 symbols
  // would get codes up to 23 bits, which deflate cannot carry (zlib's inflate refuses lengths over
  // 15, and an incomplete code). One row of ~121 000 bytes in one block; the bytes are shuffled,
  // with a pixel of 8 bytes so that few matches form.
  std::vector<std::uint8_t> bytes;
  std::uint32_t a = 1, b = 1;
  for (int s = 0; s < 24; ++s) {
    bytes.insert(bytes.end(), a, std::uint8_t(s * 10));
    const std::uint32_t c = a + b;
    a = b;
    b = c;
  }
  std::mt19937 rng(3);
  std::shuffle(bytes.begin(), bytes.end(), rng);
  Rows rows;
  rows.reserve(bytes.size() + 1);
  rows.push_back(0);  // the filter byte
  rows.insert(rows.end(), bytes.begin(), bytes.end());
  expect_round_trip(rows, rows.size(), 8, "Fibonacci counts");
}

// Rows of a background with copies of a few random motifs at random places: repeats at every
// distance, which only the hashed matches find. With `far`, each motif is used in one band of
// rows only and comes back 40 KiB later, beyond deflate's window.
Rows motif_rows(std::mt19937& rng, std::size_t row_bytes, int height, bool far) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::vector<std::uint8_t>> motifs(8);
  for (auto& m : motifs) {
    m.resize(5 + rng() % 20);
    for (auto& b : m) b = std::uint8_t(byte(rng));
  }
  Rows rows(row_bytes * std::size_t(height), 7);
  for (int y = 0; y < height; ++y) {
    std::uint8_t* r = rows.data() + std::size_t(y) * row_bytes;
    r[0] = 0;
    const std::size_t band = far ? std::size_t(y) * row_bytes / 40960 % motifs.size() : 0;
    for (int copy = 0; copy < 6; ++copy) {
      const auto& m = motifs[far ? band : rng() % motifs.size()];
      if (m.size() + 1 >= row_bytes) continue;
      const std::size_t at = 1 + rng() % (row_bytes - m.size() - 1);
      std::copy(m.begin(), m.end(), r + at);
    }
  }
  return rows;
}

TEST(PngDeflate, HashedMatchesRoundTripAndPay) {
  const unsigned seed = 5;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  for (const std::size_t row_bytes : {std::size_t(9), std::size_t(301), std::size_t(3001)}) {
    for (const bool far : {false, true}) {
      for (const int bpp : {1, 3, 8}) {
        const Rows rows = motif_rows(rng, row_bytes, 200, far);
        const std::string what = "motifs, rows of " + std::to_string(row_bytes) +
                                 (far ? ", far" : "") + ", " + std::to_string(bpp) +
                                 " bytes a pixel";
        expect_round_trip(rows, row_bytes, bpp, what);
        expect_round_trip(rows, row_bytes, bpp, what + ", no search", false);
        // Rows of 3 001 bytes hold about 3 % motif bytes; rows of 301 about 30 %, which the
        // encoder counts as dense and does not search.
        if (row_bytes == 3001 && !far) {
          EXPECT_LT(encode(rows, row_bytes, bpp).size(), encode(rows, row_bytes, bpp, false).size())
              << what;
        }
      }
    }
  }
}

TEST(PngDeflate, SlidingWindowOfShortRowsRoundTrips) {
  // 7-byte rows: the kept history slides many times; repeats reach back across each slide.
  const unsigned seed = 9;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  const Rows rows = motif_rows(rng, 7, 40000, false);
  expect_round_trip(rows, 7, 1, "40 000 rows of 7 bytes");
}

TEST(PngDeflate, SameRowsGiveTheSameStreamOnOneThread) {
  // The history and the hash table are kept for the thread's next encoder (png_deflate.h): a
  // stream must not depend on what the encoder before it saw.
  const unsigned seed = 13;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  const Rows rows = motif_rows(rng, 301, 120, false);
  const std::vector<std::uint8_t> first = encode(rows, 301, 3);
  (void)encode(motif_rows(rng, 3001, 50, true), 3001, 3);
  (void)encode(motif_rows(rng, 9, 50, false), 9, 1);
  EXPECT_EQ(encode(rows, 301, 3), first);
}

TEST(PngDeflate, OneByteRowsRoundTrip) {
  // Rows of only a filter byte (a 0-pixel row cannot be a PNG, but the encoder takes any row).
  const Rows rows(50, 0);
  expect_round_trip(rows, 1, 1, "50 rows of one byte");
}

}  // namespace
}  // namespace ndr
