#include <ndrender/core/simd.h>
#include <ndrender/encode/png_row_filter.h>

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

template <PngFilterType kType>
void filter_with(const std::uint8_t* row, const std::uint8_t* up, std::size_t n, std::size_t bpp,
                 std::uint8_t* out) {
  if (up) {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = static_cast<std::uint8_t>(row[i] - prediction<kType, true>(row, up, i, bpp));
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = static_cast<std::uint8_t>(row[i] - prediction<kType, false>(row, up, i, bpp));
    }
  }
}

#if NDRENDER_X86_SIMD
// Paeth with a row above, 16 bytes at a time from byte bpp on (SSE2, part of x86-64): encoding
// reads only raw bytes, so every byte's prediction is independent of the others. Returns the
// index of the first byte not done.
std::size_t paeth_sse2(const std::uint8_t* row, const std::uint8_t* up, std::size_t n,
                       std::size_t bpp, std::uint8_t* out) {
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
  const auto load = [](const std::uint8_t* p) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  };
  std::size_t i = bpp;
  for (; i + 16 <= n; i += 16) {
    const __m128i x = load(row + i), a = load(row + i - bpp), b = load(up + i),
                  c = load(up + i - bpp);
    const __m128i lo = half(_mm_unpacklo_epi8(x, zero), _mm_unpacklo_epi8(a, zero),
                            _mm_unpacklo_epi8(b, zero), _mm_unpacklo_epi8(c, zero));
    const __m128i hi = half(_mm_unpackhi_epi8(x, zero), _mm_unpackhi_epi8(a, zero),
                            _mm_unpackhi_epi8(b, zero), _mm_unpackhi_epi8(c, zero));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(lo, hi));
  }
  return i;
}
#endif

// Σ |byte as signed|, stopping once it reaches `limit` (it can no longer win).
std::uint64_t signed_sum(const std::uint8_t* bytes, std::size_t n, std::uint64_t limit) {
  std::uint64_t sum = 0;
  for (std::size_t start = 0; start < n && sum < limit; start += 4096) {
    const std::size_t end = start + 4096 < n ? start + 4096 : n;
    for (std::size_t i = start; i < end; ++i) sum += bytes[i] < 128 ? bytes[i] : 256 - bytes[i];
  }
  return sum;
}

}  // namespace

void filter_row(PngFilterType type, const std::uint8_t* row, const std::uint8_t* above,
                std::size_t n, std::size_t bpp, std::uint8_t* out) {
  out[0] = static_cast<std::uint8_t>(type);
  std::uint8_t* f = out + 1;
  if (type == PngFilterType::kNone) {
    std::memcpy(f, row, n);
    return;
  }
  switch (type) {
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
#if NDRENDER_X86_SIMD
      if (above && n >= bpp + 16) {
        const std::size_t done = paeth_sse2(row, above, n, bpp, f);
        for (std::size_t i = 0; i < bpp; ++i) f[i] = std::uint8_t(row[i] - above[i]);
        for (std::size_t i = done; i < n; ++i) {
          f[i] = std::uint8_t(row[i] - paeth_predictor(row[i - bpp], above[i], above[i - bpp]));
        }
        break;
      }
#endif
      filter_with<PngFilterType::kPaeth>(row, above, n, bpp, f);
      break;
  }
}

PngFilterType filter_row_adaptive(const std::uint8_t* row, const std::uint8_t* above, std::size_t n,
                                  std::size_t bpp, std::uint8_t* out, std::uint8_t* scratch) {
  // The candidates in the heuristic's order; ties keep the earlier one (libpng's order).
  constexpr PngFilterType kCandidates[] = {PngFilterType::kNone, PngFilterType::kSub,
                                           PngFilterType::kUp, PngFilterType::kAverage,
                                           PngFilterType::kPaeth};
  PngFilterType best = PngFilterType::kNone;
  std::uint64_t best_sum = UINT64_MAX;
  for (PngFilterType type : kCandidates) {
    if (!above && (type == PngFilterType::kUp || type == PngFilterType::kAverage ||
                   type == PngFilterType::kPaeth)) {
      continue;  // against zeros: Up is None, Average is Sub's half, Paeth is Sub
    }
    filter_row(type, row, above, n, bpp, scratch);
    const std::uint64_t sum = signed_sum(scratch + 1, n, best_sum);
    if (sum < best_sum) {
      best_sum = sum;
      best = type;
      std::memcpy(out, scratch, n + 1);
    }
  }
  return best;
}

}  // namespace ndr
