#include <ndrender/core/simd.h>
#include <ndrender/encode/png_row_filter.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#if NDRENDER_X86_SIMD
#include <emmintrin.h>
#endif

namespace ndr {

namespace {

// PNG specification §9.4: the one of a, b, c nearest to a + b − c, ties in that order.
inline int paeth_predictor(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// The prediction of byte i from the row decoded so far (`row`) and the one above (`up`; for the
// first row, kAbove is false and b = c = 0). One loop per filter and case keeps each loop simple
// enough to vectorise.
template <PngFilterType kType, bool kAbove>
inline int prediction(const std::uint8_t* row, const std::uint8_t* up, std::size_t i,
                      std::size_t bpp) {
  const int a = i >= bpp ? row[i - bpp] : 0;
  const int b = kAbove ? up[i] : 0;
  if constexpr (kType == PngFilterType::kSub) return a;
  if constexpr (kType == PngFilterType::kUp) return b;
  if constexpr (kType == PngFilterType::kAverage) return (a + b) >> 1;
  if constexpr (kType == PngFilterType::kPaeth) {
    const int c = kAbove && i >= bpp ? up[i - bpp] : 0;
    return paeth_predictor(a, b, c);
  }
  return 0;
}

#if NDRENDER_X86_SIMD
template <PngFilterType kType>
std::size_t filter_sse2(const std::uint8_t* row, const std::uint8_t* up, std::size_t n,
                        std::size_t bpp, std::uint8_t* out, const std::uint64_t* flat_bits);
#endif

// `flat_bits` (or nullptr): bit k set if the 16 bytes from bpp + 16k on are flat (filter_sse2).
template <PngFilterType kType>
void filter_with(const std::uint8_t* row, const std::uint8_t* up, std::size_t n, std::size_t bpp,
                 std::uint8_t* out, const std::uint64_t* flat_bits = nullptr) {
  if (up) {
    std::size_t from = 0;
#if NDRENDER_X86_SIMD
    if (n >= bpp + 16) {
      for (std::size_t i = 0; i < bpp; ++i) {
        out[i] = static_cast<std::uint8_t>(row[i] - prediction<kType, true>(row, up, i, bpp));
      }
      from = filter_sse2<kType>(row, up, n, bpp, out, flat_bits);
    }
#endif
    for (std::size_t i = from; i < n; ++i) {
      out[i] = static_cast<std::uint8_t>(row[i] - prediction<kType, true>(row, up, i, bpp));
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = static_cast<std::uint8_t>(row[i] - prediction<kType, false>(row, up, i, bpp));
    }
  }
}

#if NDRENDER_X86_SIMD
inline __m128i load16(const std::uint8_t* p) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}

// x − PaethPredictor(a, b, c) for 16 bytes, in 16-bit lanes (SSE2 has no unsigned 8-bit compare).
inline __m128i paeth_residuals(__m128i x, __m128i a, __m128i b, __m128i c) {
  const __m128i zero = _mm_setzero_si128(), low = _mm_set1_epi16(0xff);
  const auto half = [&](__m128i x, __m128i a, __m128i b, __m128i c) {
    const __m128i bc = _mm_sub_epi16(b, c), ac = _mm_sub_epi16(a, c);
    const auto abs16 = [&](__m128i v) { return _mm_max_epi16(v, _mm_sub_epi16(zero, v)); };
    const __m128i pa = abs16(bc), pb = abs16(ac), pc = abs16(_mm_add_epi16(bc, ac));
    const __m128i not_a = _mm_or_si128(_mm_cmpgt_epi16(pa, pb), _mm_cmpgt_epi16(pa, pc));
    const __m128i take_c = _mm_cmpgt_epi16(pb, pc);
    const __m128i b_or_c = _mm_or_si128(_mm_and_si128(take_c, c), _mm_andnot_si128(take_c, b));
    const __m128i pred = _mm_or_si128(_mm_and_si128(not_a, b_or_c), _mm_andnot_si128(not_a, a));
    return _mm_and_si128(_mm_sub_epi16(x, pred), low);
  };
  const __m128i lo = half(_mm_unpacklo_epi8(x, zero), _mm_unpacklo_epi8(a, zero),
                          _mm_unpacklo_epi8(b, zero), _mm_unpacklo_epi8(c, zero));
  const __m128i hi = half(_mm_unpackhi_epi8(x, zero), _mm_unpackhi_epi8(a, zero),
                          _mm_unpackhi_epi8(b, zero), _mm_unpackhi_epi8(c, zero));
  return _mm_packus_epi16(lo, hi);
}

// 16 bytes equal to their three neighbours: a flat background, which Sub, Up, Average and Paeth
// all predict exactly.
inline bool is_flat(__m128i x, __m128i a, __m128i b, __m128i c) {
  const __m128i flat = _mm_and_si128(_mm_cmpeq_epi8(x, a),
                                     _mm_and_si128(_mm_cmpeq_epi8(x, b), _mm_cmpeq_epi8(x, c)));
  return _mm_movemask_epi8(flat) == 0xffff;
}

// Sub, Up, Average or Paeth with a row above, 16 bytes at a time from byte bpp on. Up is one
// subtraction. The others give zeros without the arithmetic for flat bytes (read from
// `flat_bits` if given, else found here); Paeth's test is cheaper: where the row equals the one
// above over the 16 bytes and the bpp before them (b = x, c = a), its prediction is b, or a if
// a = x, so x itself. Returns the index of the first byte not done.
template <PngFilterType kType>
std::size_t filter_sse2(const std::uint8_t* row, const std::uint8_t* up, std::size_t n,
                        std::size_t bpp, std::uint8_t* out, const std::uint64_t* flat_bits) {
  const __m128i zero = _mm_setzero_si128(), one = _mm_set1_epi8(1);
  const auto store = [out](std::size_t i, __m128i v) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), v);
  };
  std::size_t i = bpp;
  bool before_equal = kType == PngFilterType::kPaeth && std::memcmp(row, up, bpp) == 0;
  for (std::size_t k = 0; i + 16 <= n; i += 16, ++k) {
    if (flat_bits && (flat_bits[k / 64] >> (k % 64) & 1)) {
      store(i, zero);
      continue;
    }
    const __m128i x = load16(row + i), b = load16(up + i);
    if constexpr (kType == PngFilterType::kUp) {
      store(i, _mm_sub_epi8(x, b));
      continue;
    }
    if (kType == PngFilterType::kPaeth && !flat_bits) {
      const bool equal = _mm_movemask_epi8(_mm_cmpeq_epi8(x, b)) == 0xffff;
      if (equal && before_equal) {
        store(i, zero);
        continue;
      }
      before_equal = equal;
    }
    const __m128i a = load16(row + i - bpp), c = load16(up + i - bpp);
    __m128i r = zero;
    if (kType == PngFilterType::kPaeth || flat_bits || !is_flat(x, a, b, c)) {
      if constexpr (kType == PngFilterType::kSub) r = _mm_sub_epi8(x, a);
      if constexpr (kType == PngFilterType::kAverage) {
        r = _mm_sub_epi8(x,
                         _mm_sub_epi8(_mm_avg_epu8(a, b), _mm_and_si128(_mm_xor_si128(a, b), one)));
      }
      if constexpr (kType == PngFilterType::kPaeth) r = paeth_residuals(x, a, b, c);
    }
    store(i, r);
  }
  return i;
}

inline std::uint64_t total64(__m128i v) {
  return std::uint64_t(_mm_cvtsi128_si64(v)) +
         std::uint64_t(_mm_cvtsi128_si64(_mm_unpackhi_epi64(v, v)));
}

// Adds Σ |byte as signed| of the 16 bytes d to the two 64-bit lanes of `sum`.
inline __m128i add_signed_sum(__m128i sum, __m128i d) {
  const __m128i zero = _mm_setzero_si128();
  return _mm_add_epi64(sum, _mm_sad_epu8(_mm_min_epu8(d, _mm_sub_epi8(zero, d)), zero));
}

// The sums of Sub's, Up's, Average's and Paeth's outputs over bytes bpp … from a row with a row
// above, 16 bytes at a time; adds them to sums[1 … 4], sets bit k of flat_bits where the 16 bytes
// from bpp + 16k on are flat (and add nothing to any sum) and returns the index of the first byte
// not done.
std::size_t filter_sums_sse2(const std::uint8_t* row, const std::uint8_t* up, std::size_t n,
                             std::size_t bpp, std::uint64_t sums[5], std::uint64_t* flat_bits) {
  __m128i sub = _mm_setzero_si128(), upper = sub, average = sub, paeth = sub;
  const __m128i one = _mm_set1_epi8(1);
  std::size_t i = bpp;
  for (std::size_t k = 0; i + 16 <= n; i += 16, ++k) {
    const __m128i x = load16(row + i), a = load16(row + i - bpp), b = load16(up + i),
                  c = load16(up + i - bpp);
    if (k % 64 == 0) flat_bits[k / 64] = 0;
    if (is_flat(x, a, b, c)) {
      flat_bits[k / 64] |= std::uint64_t{1} << (k % 64);
      continue;
    }
    sub = add_signed_sum(sub, _mm_sub_epi8(x, a));
    upper = add_signed_sum(upper, _mm_sub_epi8(x, b));
    const __m128i floor_mean =
        _mm_sub_epi8(_mm_avg_epu8(a, b), _mm_and_si128(_mm_xor_si128(a, b), one));
    average = add_signed_sum(average, _mm_sub_epi8(x, floor_mean));
    paeth = add_signed_sum(paeth, paeth_residuals(x, a, b, c));
  }
  sums[1] += total64(sub);
  sums[2] += total64(upper);
  sums[3] += total64(average);
  sums[4] += total64(paeth);
  return i;
}

// Σ |byte as signed| of row[from … n), 16 bytes at a time, stopping once it exceeds `limit`
// (None can then no longer win): the result is exact while it is at most `limit`.
std::uint64_t none_sum_sse2(const std::uint8_t* row, std::size_t n, std::uint64_t limit) {
  std::uint64_t sum = 0;
  std::size_t i = 0;
  while (i + 16 <= n && sum <= limit) {
    __m128i block = _mm_setzero_si128();
    for (const std::size_t end = std::min(n, i + 1024); i + 16 <= end; i += 16) {
      block = add_signed_sum(block, load16(row + i));
    }
    sum += total64(block);
  }
  for (; i < n && sum <= limit; ++i) sum += row[i] < 128 ? row[i] : 256 - row[i];
  return sum;
}
#endif

}  // namespace

void filter_row(PngFilterType type, const std::uint8_t* row, const std::uint8_t* above,
                std::size_t n, std::size_t bpp, std::uint8_t* out) {
  out[0] = static_cast<std::uint8_t>(type);
  std::uint8_t* f = out + 1;
  switch (type) {
    case PngFilterType::kNone:
      std::memcpy(f, row, n);
      break;
    case PngFilterType::kSub:
      filter_with<PngFilterType::kSub>(row, above, n, bpp, f);
      break;
    case PngFilterType::kUp:
      filter_with<PngFilterType::kUp>(row, above, n, bpp, f);
      break;
    case PngFilterType::kAverage:
      filter_with<PngFilterType::kAverage>(row, above, n, bpp, f);
      break;
    default:
      filter_with<PngFilterType::kPaeth>(row, above, n, bpp, f);
      break;
  }
}

namespace {

inline std::uint64_t signed_abs(int d) {
  const auto b = std::uint8_t(d);
  return b < 128 ? b : 256 - b;
}

// Adds bytes [from, to) of each filter's output to sums[] (sums[0], None's, only if `none`).
void add_scalar_sums(const std::uint8_t* row, const std::uint8_t* above, std::size_t from,
                     std::size_t to, std::size_t bpp, bool none, std::uint64_t sums[5]) {
  for (std::size_t k = from; k < to; ++k) {
    const int x = row[k], a = k >= bpp ? row[k - bpp] : 0;
    if (none) sums[0] += signed_abs(x);
    sums[1] += signed_abs(x - a);
    if (above) {
      const int b = above[k], c = k >= bpp ? above[k - bpp] : 0;
      sums[2] += signed_abs(x - b);
      sums[3] += signed_abs(x - ((a + b) >> 1));
      sums[4] += signed_abs(x - paeth_predictor(a, b, c));
    }
  }
}

#if NDRENDER_X86_SIMD
// The heuristic with a row above and n >= bpp + 16, in SSE2: Sub's to Paeth's sums and the flat
// bytes in one pass, then None's sum only as far as it can still win, then the filter, which
// writes zeros for the flat bytes without reading them again. Returns the filter chosen.
PngFilterType adaptive_sse2(const std::uint8_t* row, const std::uint8_t* above, std::size_t n,
                            std::size_t bpp, std::uint8_t* out) {
  constexpr std::size_t kMaxChunks = 8192;  // rows of up to 128 KiB keep their flat bytes' bits
  std::uint64_t bits[kMaxChunks / 64];
  std::uint64_t sums[5] = {0, 0, 0, 0, 0};
  const bool keep_bits = (n - bpp) / 16 <= kMaxChunks;
  std::size_t done;
  if (keep_bits) {
    add_scalar_sums(row, above, 0, bpp, bpp, false, sums);
    done = filter_sums_sse2(row, above, n, bpp, sums, bits);
  } else {
    done = 0;  // a very long row: scalar sums, and filter_sse2 finds the flat bytes again
  }
  add_scalar_sums(row, above, done, n, bpp, false, sums);
  int best = 1;
  for (int k = 2; k < 5; ++k) {
    if (sums[k] < sums[best]) best = k;
  }
  if (none_sum_sse2(row, n, sums[best]) <= sums[best]) best = 0;  // None first on a tie
  const auto type = static_cast<PngFilterType>(best);
  const std::uint64_t* flat = keep_bits ? bits : nullptr;
  out[0] = std::uint8_t(type);
  switch (type) {
    case PngFilterType::kNone:
      std::memcpy(out + 1, row, n);
      break;
    case PngFilterType::kSub:
      filter_with<PngFilterType::kSub>(row, above, n, bpp, out + 1, flat);
      break;
    case PngFilterType::kUp:
      filter_with<PngFilterType::kUp>(row, above, n, bpp, out + 1, flat);
      break;
    case PngFilterType::kAverage:
      filter_with<PngFilterType::kAverage>(row, above, n, bpp, out + 1, flat);
      break;
    default:
      filter_with<PngFilterType::kPaeth>(row, above, n, bpp, out + 1, flat);
      break;
  }
  return type;
}
#endif

}  // namespace

PngFilterType filter_row_adaptive(const std::uint8_t* row, const std::uint8_t* above, std::size_t n,
                                  std::size_t bpp, std::uint8_t* out) {
  // The sum of each filter's output, in the heuristic's order; ties keep the earlier one
  // (libpng's order).
  if (above && std::memcmp(row, above, n) == 0) {
    // Up gives zeros, the least sum; only an all-zero row ties, and None comes first.
    const bool zeros = std::all_of(row, row + n, [](std::uint8_t b) { return b == 0; });
    out[0] = std::uint8_t(zeros ? PngFilterType::kNone : PngFilterType::kUp);
    std::memset(out + 1, 0, n);
    return zeros ? PngFilterType::kNone : PngFilterType::kUp;
  }
#if NDRENDER_X86_SIMD
  if (above && n >= bpp + 16) return adaptive_sse2(row, above, n, bpp, out);
#endif
  // Without a row above, Up is None, Average is Sub's half and Paeth is Sub, so only None and Sub
  // are tried.
  std::uint64_t sums[5] = {0, 0, 0, 0, 0};
  add_scalar_sums(row, above, 0, n, bpp, true, sums);
  const int candidates = above ? 5 : 2;
  int best = 0;
  for (int k = 1; k < candidates; ++k) {
    if (sums[k] < sums[best]) best = k;
  }
  const auto type = static_cast<PngFilterType>(best);
  filter_row(type, row, above, n, bpp, out);
  return type;
}

}  // namespace ndr
