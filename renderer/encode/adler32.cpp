#include <ndrender/core/simd.h>
#include <ndrender/encode/adler32.h>

#include <algorithm>

#if NDRENDER_X86_SIMD
#include <emmintrin.h>
#endif

namespace ndr {

namespace {

constexpr std::uint32_t kModulus = 65521;  // the largest prime below 2^16
// The most bytes between reductions before s2 can pass 2^32 − 1 (zlib's NMAX): the largest n
// with 255·n·(n + 1)/2 + (n + 1)·(kModulus − 1) < 2^32.
constexpr std::size_t kMaxRun = 5552;

}  // namespace

std::uint32_t adler32_update(std::uint32_t adler, const std::uint8_t* data, std::size_t size) {
  std::uint32_t s1 = adler & 0xffff, s2 = adler >> 16;
#if NDRENDER_X86_SIMD
  const bool sse2 = simd_level() >= SimdLevel::kSse2;
#endif
  while (size > 0) {
    std::size_t n = std::min(size, kMaxRun);
    size -= n;
#if NDRENDER_X86_SIMD
    const std::size_t blocks = sse2 ? n / 16 : 0;
    if (blocks > 0) {
      const __m128i zero = _mm_setzero_si128();
      // Weights n − i for the 16 bytes of a block: 16…9 for the low half, 8…1 for the high.
      const __m128i weights_lo = _mm_setr_epi16(16, 15, 14, 13, 12, 11, 10, 9);
      const __m128i weights_hi = _mm_setr_epi16(8, 7, 6, 5, 4, 3, 2, 1);
      __m128i sum = zero;         // Σ bᵢ so far (two 64-bit lanes)
      __m128i sum_before = zero;  // Σ over blocks of the Σ bᵢ before each block
      __m128i weighted = zero;    // Σ over blocks of Σ (16 − i)·bᵢ (four 32-bit lanes)
      for (std::size_t b = 0; b < blocks; ++b, data += 16) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data));
        sum_before = _mm_add_epi32(sum_before, sum);
        sum = _mm_add_epi32(sum, _mm_sad_epu8(v, zero));
        weighted = _mm_add_epi32(weighted, _mm_madd_epi16(_mm_unpacklo_epi8(v, zero), weights_lo));
        weighted = _mm_add_epi32(weighted, _mm_madd_epi16(_mm_unpackhi_epi8(v, zero), weights_hi));
      }
      alignas(16) std::uint32_t a[4], c[4], w[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(a), sum);
      _mm_store_si128(reinterpret_cast<__m128i*>(c), sum_before);
      _mm_store_si128(reinterpret_cast<__m128i*>(w), weighted);
      const std::uint64_t block_sum = std::uint64_t(a[0]) + a[2];
      const std::uint64_t before = std::uint64_t(c[0]) + c[2];
      const std::uint64_t weight = std::uint64_t(w[0]) + w[1] + w[2] + w[3];
      s2 = std::uint32_t((s2 + 16 * blocks * std::uint64_t(s1) + 16 * before + weight) % kModulus);
      s1 = std::uint32_t((s1 + block_sum) % kModulus);
      n -= 16 * blocks;
    }
#endif
    for (; n > 0; --n) {
      s1 += *data++;
      s2 += s1;
    }
    s1 %= kModulus;
    s2 %= kModulus;
  }
  return s2 << 16 | s1;
}

}  // namespace ndr
