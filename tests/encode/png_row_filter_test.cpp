// PNG's row filters (encode/png_row_filter.h) against a reference written here from the PNG
// specification's formulas, byte by byte (§9.2-9.4), and the adaptive choice against the sums of
// all five filters' outputs. Exact: filters are integer arithmetic modulo 256.
#include <gtest/gtest.h>
#include <ndrender/encode/png_row_filter.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

namespace ndr {
namespace {

using ByteVector = std::vector<std::uint8_t>;

// The specification's pseudocode for one filtered byte (x, a left, b above, c above-left).
std::uint8_t reference_byte(int type, int x, int a, int b, int c) {
  int predictor = 0;
  if (type == 1) predictor = a;
  if (type == 2) predictor = b;
  if (type == 3) predictor = (a + b) / 2;
  if (type == 4) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    predictor = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
  }
  return static_cast<std::uint8_t>((x - predictor) & 0xff);
}

ByteVector reference_filter(int type, const ByteVector& row, const ByteVector* above,
                            std::size_t bpp) {
  ByteVector out(row.size() + 1);
  out[0] = static_cast<std::uint8_t>(type);
  for (std::size_t i = 0; i < row.size(); ++i) {
    const int a = i >= bpp ? row[i - bpp] : 0;
    const int b = above ? (*above)[i] : 0;
    const int c = above && i >= bpp ? (*above)[i - bpp] : 0;
    out[i + 1] = reference_byte(type, row[i], a, b, c);
  }
  return out;
}

long signed_sum(const ByteVector& filtered) {
  long sum = 0;
  for (std::size_t i = 1; i < filtered.size(); ++i) {
    sum += filtered[i] < 128 ? filtered[i] : 256 - filtered[i];
  }
  return sum;
}

// Rows with runs (line art), smooth ramps (where filters win) and noise, so every filter wins
// somewhere.
ByteVector random_row(std::mt19937& rng, std::size_t n) {
  ByteVector row(n);
  const int kind = int(rng() % 3);
  std::uint8_t v = std::uint8_t(rng());
  for (std::size_t i = 0; i < n; ++i) {
    if (kind == 0 && rng() % 8 == 0) v = std::uint8_t(rng());
    if (kind == 1) v = std::uint8_t(v + rng() % 3);
    if (kind == 2) v = std::uint8_t(rng());
    row[i] = v;
  }
  return row;
}

TEST(PngRowFilter, EveryFilterMatchesTheSpecification) {
  const unsigned seed = 20261225;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  for (std::size_t bpp : {1, 2, 3, 4, 6, 8}) {
    for (int trial = 0; trial < 40; ++trial) {
      const std::size_t n = bpp * (1 + rng() % 50);
      const ByteVector above = random_row(rng, n), row = random_row(rng, n);
      for (int type = 0; type <= 4; ++type) {
        for (const ByteVector* up : {&above, static_cast<const ByteVector*>(nullptr)}) {
          ByteVector out(n + 1);
          filter_row(static_cast<PngFilterType>(type), row.data(), up ? up->data() : nullptr, n,
                     bpp, out.data());
          EXPECT_EQ(out, reference_filter(type, row, up, bpp))
              << "filter " << type << ", bpp " << bpp << (up ? "" : ", first row");
        }
      }
    }
  }
}

TEST(PngRowFilter, PaethSixteenBytesAtATimeMatchesTheSpecification) {
  // The SSE2 Paeth loop (16 bytes a step from byte bpp on, the rest byte by byte): every row
  // length from one pixel to past several steps, and bytes 0 and 255 only, where a + b − 2c spans
  // −510…510 and ties between the three predictions are common.
  const unsigned seed = 1225;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  for (std::size_t bpp : {1, 2, 3, 4, 6, 8}) {
    for (std::size_t pixels = 1; pixels <= 80; ++pixels) {
      const std::size_t n = bpp * pixels;
      ByteVector above(n), row(n);
      for (std::size_t i = 0; i < n; ++i) {
        above[i] = (rng() & 1) ? 255 : 0;
        row[i] = pixels % 2 ? std::uint8_t(rng()) : ((rng() & 1) ? 255 : 0);
      }
      ByteVector out(n + 1);
      filter_row(PngFilterType::kPaeth, row.data(), above.data(), n, bpp, out.data());
      ASSERT_EQ(out, reference_filter(4, row, &above, bpp)) << "bpp " << bpp << ", n " << n;
    }
  }
}

TEST(PngRowFilter, AdaptiveTakesTheLeastSignedSum) {
  const unsigned seed = 7;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  int wins[5] = {};
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t bpp = 1 + rng() % 8, n = bpp * (1 + rng() % 40);
    const ByteVector above = random_row(rng, n), row = random_row(rng, n);
    ByteVector out(n + 1);
    const PngFilterType chosen = filter_row_adaptive(row.data(), above.data(), n, bpp, out.data());
    // The first filter, in the order 0…4, whose sum is least.
    int best = 0;
    long best_sum = signed_sum(reference_filter(0, row, &above, bpp));
    for (int type = 1; type <= 4; ++type) {
      const long sum = signed_sum(reference_filter(type, row, &above, bpp));
      if (sum < best_sum) best = type, best_sum = sum;
    }
    ASSERT_EQ(int(chosen), best) << "trial " << trial;
    EXPECT_EQ(out, reference_filter(best, row, &above, bpp));
    ++wins[best];
  }
  for (int type = 0; type <= 4; ++type) EXPECT_GT(wins[type], 0) << "filter " << type;
}

// Line art: a flat background (16 bytes equal to their three neighbours add to None's sum only),
// or a ramp or noise that the row above repeats, with a few short strokes in this row and others
// in the row above, at every pixel size and at lengths around the 16-byte steps.
TEST(PngRowFilter, AdaptiveOnFlatBackgroundWithStrokes) {
  const unsigned seed = 11;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 1500; ++trial) {
    const std::size_t bpp = 1 + rng() % 8, n = bpp * (1 + rng() % 80);
    ByteVector row(n), above(n);
    const int base = trial % 3;
    for (std::size_t i = 0; i < n; ++i) {
      row[i] = above[i] = base == 0   ? std::uint8_t(200 + i % bpp)
                          : base == 1 ? std::uint8_t(i / bpp * 3)
                                      : std::uint8_t(rng());
    }
    for (ByteVector* r : {&row, &above}) {
      for (int stroke = int(rng() % 4); stroke > 0; --stroke) {
        const std::size_t at = rng() % n, length = 1 + rng() % 6;
        for (std::size_t i = at; i < n && i < at + length; ++i) (*r)[i] = std::uint8_t(rng());
      }
    }
    ByteVector out(n + 1);
    const PngFilterType chosen = filter_row_adaptive(row.data(), above.data(), n, bpp, out.data());
    int best = 0;
    long best_sum = signed_sum(reference_filter(0, row, &above, bpp));
    for (int type = 1; type <= 4; ++type) {
      const long sum = signed_sum(reference_filter(type, row, &above, bpp));
      if (sum < best_sum) best = type, best_sum = sum;
    }
    ASSERT_EQ(int(chosen), best) << "trial " << trial << ", bpp " << bpp << ", n " << n;
    ASSERT_EQ(out, reference_filter(best, row, &above, bpp)) << "trial " << trial;
  }
}

// The SSE2 filters skip arithmetic where the bytes are flat (all four filters) or repeat the row
// above (Paeth): rows of a flat background, a ramp or noise that the row above repeats but for a
// few short strokes, each filter against the specification.
TEST(PngRowFilter, EveryFilterOnRowsThatRepeatTheRowAbove) {
  const unsigned seed = 17;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 900; ++trial) {
    const std::size_t bpp = 1 + rng() % 8, n = bpp * (1 + rng() % 80);
    ByteVector row(n), above(n);
    const int base = trial % 3;
    for (std::size_t i = 0; i < n; ++i) {
      row[i] = above[i] = base == 0   ? std::uint8_t(200 + i % bpp)
                          : base == 1 ? std::uint8_t(i / bpp * 3)
                                      : std::uint8_t(rng());
    }
    for (ByteVector* r : {&row, &above}) {
      for (int stroke = int(rng() % 3); stroke > 0; --stroke) {
        const std::size_t at = rng() % n, length = 1 + rng() % 6;
        for (std::size_t i = at; i < n && i < at + length; ++i) (*r)[i] = std::uint8_t(rng());
      }
    }
    for (int type = 1; type <= 4; ++type) {
      ByteVector out(n + 1);
      filter_row(PngFilterType(type), row.data(), above.data(), n, bpp, out.data());
      ASSERT_EQ(out, reference_filter(type, row, &above, bpp))
          << "trial " << trial << ", filter " << type << ", bpp " << bpp << ", n " << n;
    }
  }
}

TEST(PngRowFilter, FirstRowChoosesBetweenNoneAndSub) {
  // Without a row above, Up is None and Paeth is Sub; the heuristic tries None and Sub only.
  const ByteVector ramp = {10, 11, 12, 13, 14, 15, 16, 17};
  ByteVector out(ramp.size() + 1);
  EXPECT_EQ(filter_row_adaptive(ramp.data(), nullptr, ramp.size(), 1, out.data()),
            PngFilterType::kSub);
  const ByteVector flat(8, 0);
  EXPECT_EQ(filter_row_adaptive(flat.data(), nullptr, flat.size(), 1, out.data()),
            PngFilterType::kNone);
}

}  // namespace
}  // namespace ndr
