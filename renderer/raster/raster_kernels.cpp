#include <ndrender/core/simd.h>
#include <ndrender/raster/face_block_kernel.h>
#include <ndrender/raster/raster_kernels.h>
#include <ndrender/raster/scanlines.h>

namespace ndr {

namespace {

void fill_factor_portable(float* plane, const CoverageProfile& profile, const PreparedStroke& s,
                          const PixelRect& clip, const std::uint64_t* opaque) {
  const std::size_t width = static_cast<std::size_t>(clip.x1 - clip.x0);
  constexpr Target kTarget = Target::kTransmittance;
  s.gradient ? fill_rows<true, false, false, kTarget>(width, plane, nullptr, profile, s, clip,
                                                      nullptr, opaque)
             : fill_rows<false, false, false, kTarget>(width, plane, nullptr, profile, s, clip,
                                                       nullptr, opaque);
}

struct PortableIsa {};

std::size_t composite_face_block_portable(const FaceBlock& block) {
  return face_block::composite_block<PortableIsa>(block);
}

}  // namespace

const RasterKernels& portable_raster_kernels() {
  static const RasterKernels kernels{"portable", fill_factor_portable,
                                     composite_face_block_portable};
  return kernels;
}

const RasterKernels& raster_kernels() {
  static const RasterKernels& chosen = [&]() -> const RasterKernels& {
    if (simd_level() >= SimdLevel::kAvx2) {
      if (const RasterKernels* avx512 = avx512_raster_kernels()) return *avx512;
      if (const RasterKernels* avx2 = avx2_raster_kernels()) return *avx2;
    }
    return portable_raster_kernels();
  }();
  return chosen;
}

}  // namespace ndr
