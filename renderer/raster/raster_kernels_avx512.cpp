// The AVX-512 table (raster_kernels.h): AVX2's, with the faces' block kernel
// (face_block_kernel.h) compiled for AVX-512F and VL. Still eight lanes a row, but 32 vector
// registers, where a row's k-buffers and composites fit without spilling (AVX2 has 16). This file
// is compiled with -ffp-contract=off (raster/CMakeLists.txt): AVX-512 includes FMA, and a product
// and a sum contracted into one would round once where the other tables round twice. So the same
// operations in the same order, and the same bits.
#include <ndrender/core/simd.h>
#include <ndrender/raster/raster_kernels.h>

#if NDRENDER_X86_SIMD
#include <ndrender/raster/face_block_kernel.h>
#endif

namespace ndr {

#if NDRENDER_X86_SIMD
namespace {

struct Avx512Isa {};

[[gnu::target("avx2,avx512f,avx512vl"), gnu::flatten]] std::size_t composite_face_block_avx512(
    const FaceBlock& block) {
  return face_block::composite_block<Avx512Isa>(block);
}

}  // namespace
#endif

const RasterKernels* avx512_raster_kernels() {
#if NDRENDER_X86_SIMD
  static const RasterKernels* table = []() -> const RasterKernels* {
    const RasterKernels* avx2 = avx2_raster_kernels();
    if (!avx2 || !__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512vl"))
      return nullptr;
    static const RasterKernels kernels{"avx512", avx2->fill_factor, composite_face_block_avx512};
    return &kernels;
  }();
  return table;
#else
  return nullptr;
#endif
}

}  // namespace ndr
