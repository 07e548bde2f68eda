// The project's Adler-32 (encode/adler32.h) against zlib's adler32(), which defines it: every
// length from 0 to 300 at every alignment within 16 bytes, runs longer than the reduction
// interval (5 552 bytes) of all-0xff bytes (the largest sums), and a checksum carried over pieces.
#include <gtest/gtest.h>
#include <ndrender/encode/adler32.h>
#include <zlib.h>

#include <cstdint>
#include <random>
#include <vector>

namespace ndr {
namespace {

std::uint32_t zlib_adler(std::uint32_t start, const std::uint8_t* p, std::size_t n) {
  return std::uint32_t(adler32(start, p, static_cast<uInt>(n)));
}

TEST(Adler32, MatchesZlibAtEveryLengthAndAlignment) {
  std::vector<std::uint8_t> bytes(400);
  std::mt19937 rng(5);
  for (auto& b : bytes) b = std::uint8_t(rng());
  for (std::size_t offset = 0; offset < 16; ++offset) {
    for (std::size_t n = 0; n <= 300; ++n) {
      ASSERT_EQ(adler32_update(1, bytes.data() + offset, n),
                zlib_adler(1, bytes.data() + offset, n))
          << "offset " << offset << ", " << n << " bytes";
    }
  }
}

TEST(Adler32, MatchesZlibOnLongRunsOfTheLargestBytes) {
  // 0xff everywhere makes both sums grow fastest: lengths around and far past 5 552.
  const std::vector<std::uint8_t> ones(100000, 0xff);
  for (const std::size_t n : {5551u, 5552u, 5553u, 11104u, 11105u, 65536u, 100000u}) {
    EXPECT_EQ(adler32_update(1, ones.data(), n), zlib_adler(1, ones.data(), n)) << n;
  }
}

TEST(Adler32, CarriesAcrossPieces) {
  std::vector<std::uint8_t> bytes(20000);
  std::mt19937 rng(9);
  for (auto& b : bytes) b = std::uint8_t(rng());
  std::uint32_t ours = 1;
  std::size_t at = 0;
  for (const std::size_t piece : {1u, 15u, 16u, 17u, 5552u, 3u, 9000u}) {
    ours = adler32_update(ours, bytes.data() + at, piece);
    at += piece;
  }
  EXPECT_EQ(ours, zlib_adler(1, bytes.data(), at));
}

}  // namespace
}  // namespace ndr
