// The choice of DenseKernels (dense_kernels.h): the AVX2 copy where the build, the CPU and the
// SIMD level allow it.
#include <ndrender/core/simd.h>
#include <ndrender/math/dense_kernels.h>

namespace ndr {

#if NDRENDER_DENSE_KERNELS_AVX2
extern const DenseKernels kDenseKernelsAvx2;
#endif

const DenseKernels* dense_kernels() {
#if NDRENDER_DENSE_KERNELS_AVX2
  static const DenseKernels* const chosen =
      simd_level() >= SimdLevel::kAvx2 && __builtin_cpu_supports("fma") ? &kDenseKernelsAvx2
                                                                        : nullptr;
  return chosen;
#else
  return nullptr;
#endif
}

}  // namespace ndr
