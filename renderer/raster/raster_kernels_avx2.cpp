#include <ndrender/core/simd.h>
#include <ndrender/raster/raster_kernels.h>

#if NDRENDER_X86_SIMD
#include <immintrin.h>
#include <ndrender/raster/face_block_kernel.h>
#include <ndrender/raster/scanlines.h>
#endif

namespace ndr {

#if NDRENDER_X86_SIMD
namespace {

// A transmittance run with AVX2 (eight lanes, the table read by one gather, the last lanes
// masked): every pixel's factor is the portable run's, bit for bit — the same operations in the
// same order, and no FMA (target "avx2" alone does not contract a·b + c).
struct Avx2Lanes {
  __m256 d0, dd, alpha0, alpha_step;
  const float* table;

  // 1 − α·coverage for pixels k … k+7; only the lanes of `mask` read the table when masked.
  template <bool kGradient, bool kMasked>
  [[gnu::target("avx2"), gnu::always_inline]] inline __m256 factors(int k, __m256 mask) const {
    const __m256 kf = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(k)),
                                    _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7));
    const __m256 d = _mm256_add_ps(d0, _mm256_mul_ps(kf, dd));
    const __m256i index = _mm256_cvttps_epi32(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), d));  // |d|
    __m256 coverage;
    if constexpr (kMasked) {
      coverage = _mm256_mask_i32gather_ps(_mm256_setzero_ps(), table, index, mask, 4);
    } else {
      coverage = _mm256_i32gather_ps(table, index, 4);
    }
    const __m256 alpha = kGradient ? _mm256_add_ps(alpha0, _mm256_mul_ps(kf, alpha_step)) : alpha0;
    return _mm256_sub_ps(_mm256_set1_ps(1.0f), _mm256_mul_ps(alpha, coverage));
  }
};

struct Avx2Runs {
  template <bool kGradient>
  [[gnu::target("avx2")]] static inline void transmittance(float* t, int n, float d0, float dd,
                                                           float alpha0, float alpha_step,
                                                           const CoverageProfile::Lookup& profile) {
    const Avx2Lanes run{_mm256_set1_ps(d0), _mm256_set1_ps(dd), _mm256_set1_ps(alpha0),
                        _mm256_set1_ps(alpha_step), profile.table};
    int k = 0;
    for (; k + 8 <= n; k += 8) {
      const __m256 f = run.factors<kGradient, false>(k, _mm256_setzero_ps());
      _mm256_storeu_ps(t + k, _mm256_mul_ps(_mm256_loadu_ps(t + k), f));
    }
    if (k < n) {  // the last 1 … 7 pixels: the lanes past n neither read nor write
      const __m256i mask =
          _mm256_cmpgt_epi32(_mm256_set1_epi32(n - k), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
      const __m256 f = run.factors<kGradient, true>(k, _mm256_castsi256_ps(mask));
      _mm256_maskstore_ps(t + k, mask, _mm256_mul_ps(_mm256_maskload_ps(t + k, mask), f));
    }
  }
};

// The whole stroke compiled for AVX2: flatten inlines fill_rows and all it calls into this one
// body, so that the stroke's set-up and scanlines, not only its runs, are AVX2 code (and the
// runs' gathers are inlined).
[[gnu::target("avx2"), gnu::flatten]] void fill_factor_avx2(float* plane,
                                                            const CoverageProfile& profile,
                                                            const PreparedStroke& s,
                                                            const PixelRect& clip,
                                                            const std::uint64_t* opaque) {
  const std::size_t width = static_cast<std::size_t>(clip.x1 - clip.x0);
  constexpr Target kTarget = Target::kTransmittance;
  s.gradient ? fill_rows<true, false, false, kTarget, Avx2Runs>(width, plane, nullptr, profile, s,
                                                                clip, nullptr, opaque)
             : fill_rows<false, false, false, kTarget, Avx2Runs>(width, plane, nullptr, profile, s,
                                                                 clip, nullptr, opaque);
}

struct Avx2Isa {};

[[gnu::target("avx2"), gnu::flatten]] std::size_t composite_face_block_avx2(
    const FaceBlock& block) {
  return face_block::composite_block<Avx2Isa>(block);
}

}  // namespace
#endif

const RasterKernels* avx2_raster_kernels() {
#if NDRENDER_X86_SIMD
  static const RasterKernels kernels{"avx2", fill_factor_avx2, composite_face_block_avx2};
  return supported_simd_level() >= SimdLevel::kAvx2 ? &kernels : nullptr;
#else
  return nullptr;
#endif
}

}  // namespace ndr
