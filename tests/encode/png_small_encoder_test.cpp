// The small PNG encoder (encode/png_small_encoder.h) against zlib's inflate and a reference
// unfilter written here from the PNG specification: every stream inflates to rows that, unfiltered,
// are exactly the rows given; it keeps the rows unfiltered where that compresses better (dense
// line art whose rows repeat) and filtered where filters win (smooth ramps); and it is never larger
// than Pillow's method, zlib at level 6 on the adaptively filtered rows, on these pictures.
#include <gtest/gtest.h>
#include <ndrender/encode/png_row_filter.h>
#include <ndrender/encode/png_small_encoder.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace ndr {
namespace {

using ByteVector = std::vector<std::uint8_t>;

// The decoder's side of PNG §9.2, byte by byte.
ByteVector reference_unfilter(const ByteVector& stream_rows, std::size_t row_bytes,
                              std::size_t bpp) {
  const std::size_t stride = row_bytes + 1, height = stream_rows.size() / stride;
  ByteVector out(row_bytes * height);
  for (std::size_t y = 0; y < height; ++y) {
    const std::uint8_t* f = stream_rows.data() + y * stride;
    std::uint8_t* row = out.data() + y * row_bytes;
    const std::uint8_t* up = y > 0 ? row - row_bytes : nullptr;
    for (std::size_t i = 0; i < row_bytes; ++i) {
      const int a = i >= bpp ? row[i - bpp] : 0, b = up ? up[i] : 0;
      const int c = up && i >= bpp ? up[i - bpp] : 0;
      int p = 0;
      if (f[0] == 1) p = a;
      if (f[0] == 2) p = b;
      if (f[0] == 3) p = (a + b) / 2;
      if (f[0] == 4) {
        const int q = a + b - c, pa = std::abs(q - a), pb = std::abs(q - b), pc = std::abs(q - c);
        p = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
      }
      row[i] = std::uint8_t(f[1 + i] + p);
    }
  }
  return out;
}

struct Encoded {
  ByteVector stream;
  bool filtered;
};

Encoded encode_small(const ByteVector& pixels, std::size_t row_bytes, std::size_t bpp) {
  const std::size_t height = pixels.size() / row_bytes;
  PngSmallEncoder encoder(row_bytes, bpp, height);
  for (std::size_t y = 0; y < height; ++y) encoder.add_row(pixels.data() + y * row_bytes);
  ByteVector stream = encoder.finish();
  return {stream, encoder.filtered()};
}

void expect_small_round_trip(const ByteVector& pixels, std::size_t row_bytes, std::size_t bpp,
                             const Encoded& e) {
  ByteVector rows((row_bytes + 1) * (pixels.size() / row_bytes) + 16);
  uLongf size = rows.size();
  ASSERT_EQ(uncompress(rows.data(), &size, e.stream.data(), uLong(e.stream.size())), Z_OK);
  rows.resize(size);
  ASSERT_EQ(size, (row_bytes + 1) * (pixels.size() / row_bytes));
  for (std::size_t y = 0; y < size / (row_bytes + 1); ++y) {
    const std::uint8_t type = rows[y * (row_bytes + 1)];
    ASSERT_LE(type, e.filtered ? 4 : 0) << "row " << y;
  }
  EXPECT_TRUE(reference_unfilter(rows, row_bytes, bpp) == pixels);
}

// Pillow's default: the adaptive filters, zlib level 6.
std::size_t pillow_size(const ByteVector& pixels, std::size_t row_bytes, std::size_t bpp) {
  const std::size_t height = pixels.size() / row_bytes;
  ByteVector rows((row_bytes + 1) * height);
  for (std::size_t y = 0; y < height; ++y) {
    filter_row_adaptive(pixels.data() + y * row_bytes,
                        y > 0 ? pixels.data() + (y - 1) * row_bytes : nullptr, row_bytes, bpp,
                        rows.data() + y * (row_bytes + 1));
  }
  uLongf size = compressBound(uLong(rows.size()));
  ByteVector out(size);
  compress2(out.data(), &size, rows.data(), uLong(rows.size()), 6);
  return size;
}

// Dense line art, as a 12-cube's thousands of parallel edges make it: dark, busy rows that
// repeat earlier rows at other offsets. Filters that read the row above (Paeth, which the
// heuristic prefers here) turn those repeats into new residuals; unfiltered, each row is a few
// long matches.
ByteVector line_art_picture(int w, int h, int bpp) {
  std::mt19937 rng(3);
  const std::size_t row = std::size_t(w) * bpp;
  ByteVector p(row * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < bpp; ++c) {
        const std::size_t at = std::size_t(y) * row + std::size_t(x) * bpp + c;
        if (y < 7) {
          p[at] = std::uint8_t(rng() % 40);
        } else {
          const int from = (x + 13 * y) % w;  // row y − 7, shifted
          p[at] = p[std::size_t(y - 7) * row + std::size_t(from) * bpp + c];
        }
      }
    }
  }
  return p;
}

// A smooth picture with a little noise: every pixel new, near its neighbours.
ByteVector smooth_picture(int w, int h, int bpp, unsigned seed) {
  std::mt19937 rng(seed);
  ByteVector p(std::size_t(w) * h * bpp);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < bpp; ++c)
        p[(std::size_t(y) * w + x) * bpp + c] = std::uint8_t((x + y * (c + 1)) / 3 + rng() % 3);
  return p;
}

TEST(PngSmallEncoder, RoundTripsAndChoosesTheSmallerCandidate) {
  for (int bpp : {1, 2, 3, 4, 6, 8}) {
    SCOPED_TRACE("bpp " + std::to_string(bpp));
    const int w = 157, h = 61;
    const std::size_t row_bytes = std::size_t(w) * bpp;
    const ByteVector art = line_art_picture(w, h, bpp), ramp = smooth_picture(w, h, bpp, 11u + bpp);
    const Encoded a = encode_small(art, row_bytes, bpp), r = encode_small(ramp, row_bytes, bpp);
    expect_small_round_trip(art, row_bytes, bpp, a);
    expect_small_round_trip(ramp, row_bytes, bpp, r);
    EXPECT_FALSE(a.filtered) << "dense line art of repeated rows compresses best unfiltered";
    EXPECT_TRUE(r.filtered) << "a smooth ramp compresses best filtered";
    // Tolerance none: libdeflate's level 10 on the better candidate beats zlib's level 6 on
    // Pillow's candidate on both pictures; a regression to a worse choice or level shows here.
    EXPECT_LE(a.stream.size(), pillow_size(art, row_bytes, bpp));
    EXPECT_LE(r.stream.size(), pillow_size(ramp, row_bytes, bpp));
  }
}

TEST(PngSmallEncoder, OneRowAndOnePixel) {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{1, 9}, std::pair{9, 1}}) {
    const ByteVector p = smooth_picture(w, h, 3, 5);
    expect_small_round_trip(p, std::size_t(w) * 3, 3, encode_small(p, std::size_t(w) * 3, 3));
  }
}

}  // namespace
}  // namespace ndr
