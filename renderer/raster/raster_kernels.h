#pragma once
// RasterKernels: the rasteriser's kernels for one instruction set, as a table of functions chosen
// once per process (raster_kernels()): AVX-512 or AVX2 where the build and the CPU have it and
// core/simd.h's simd_level() allows it, else the portable baseline. Each table is compiled in a
// file of its own (raster_kernels.cpp, raster_kernels_avx2.cpp) from the same scanline walk
// (scanlines.h); every table gives the same bits, which the tests check.

#include <ndrender/raster/coverage_profile.h>
#include <ndrender/raster/line_rasterizer.h>

#include <cstdint>

namespace ndr {

struct FaceBlock;

struct RasterKernels {
  const char* name;  // "portable", "avx2", "avx512"
  // A stroke's scanlines into one factor of a transmittance plane (TransmittancePlanes: one float
  // per pixel of `clip`, rows of the clip's width; the caller passes the columns' factor with the
  // stroke and the clip transposed): each factor × (1 − α·coverage). Scanlines whose pixels all
  // lie in `opaque` blocks (OpaqueMasks, for this orientation; null: none) are skipped.
  void (*fill_factor)(float* plane, const CoverageProfile& profile, const PreparedStroke& stroke,
                      const PixelRect& clip, const std::uint64_t* opaque);
  // One block of faces in any colours through its pixels' k-buffers (face_block_kernel.h): the
  // unmarked pixels composited, the pixels out of order marked; returns how many it marked.
  std::size_t (*composite_face_block)(const FaceBlock& block);
};

// The table this process uses.
const RasterKernels& raster_kernels();
// Each table, for the tests that compare them: the portable one always; AVX2's when this build
// and this CPU have it, else null.
const RasterKernels& portable_raster_kernels();
const RasterKernels* avx2_raster_kernels();
// AVX2's table with the faces' block kernel compiled for AVX-512 (AVX-512F and VL: 32 registers,
// the same eight lanes), chosen over AVX2's where the CPU has it and simd_level() allows AVX2;
// null where this build or CPU has not.
const RasterKernels* avx512_raster_kernels();

}  // namespace ndr
