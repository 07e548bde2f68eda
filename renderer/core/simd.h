#pragma once
// SimdLevel: which instruction sets the project's kernels use. Every kernel has a portable
// baseline in plain C++ (GCC vector extensions, which compile to whatever vectors the target
// has); x86-64 builds add SSE2 kernels (the PNG encoder's Adler-32 and match scan, the frame
// writer's flat-row test, streamed stores) and AVX2 kernels (the strokes' transmittance,
// raster/raster_kernels.h), each in its own function behind NDRENDER_X86_SIMD.
//
// Compile time: NDRENDER_X86_SIMD is 1 on x86 unless the build has NDRENDER_NO_SIMD (CMake
// -DNDRENDER_SIMD=OFF), which compiles every intrinsic out: the build that any CPU can run.
// Run time: simd_level() is chosen once, at first use, as the best level both the build and the
// CPU have, capped by the environment variable NDRENDER_SIMD=portable|sse2|avx2 (any other value
// caps at portable), so that one build can run its portable kernels too (the tests do: the goldens
// pass under NDRENDER_SIMD=portable). Every level draws the same bits.

#include <optional>
#include <string_view>

#if (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__) && !defined(NDRENDER_NO_SIMD)
#define NDRENDER_X86_SIMD 1
#else
#define NDRENDER_X86_SIMD 0
#endif

namespace ndr {

enum class SimdLevel { kPortable, kSse2, kAvx2 };

// The level this process uses (see above); the same for the whole run.
SimdLevel simd_level();
// The best level this build and this CPU both have, whatever the environment says.
SimdLevel supported_simd_level();

// "portable", "sse2", "avx2", and back (nullopt for any other name).
std::string_view simd_level_name(SimdLevel level);
std::optional<SimdLevel> parse_simd_level(std::string_view name);

}  // namespace ndr
