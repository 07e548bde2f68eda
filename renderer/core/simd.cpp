#include <ndrender/core/simd.h>

#include <algorithm>
#include <cstdlib>

namespace ndr {

SimdLevel supported_simd_level() {
#if NDRENDER_X86_SIMD
  static const SimdLevel level =
      __builtin_cpu_supports("avx2") ? SimdLevel::kAvx2 : SimdLevel::kSse2;
  return level;
#else
  return SimdLevel::kPortable;
#endif
}

SimdLevel simd_level() {
  static const SimdLevel level = [] {
    const SimdLevel best = supported_simd_level();
    const char* cap = std::getenv("NDRENDER_SIMD");
    if (!cap || !*cap) return best;
    // A name it does not know caps at the portable kernels: the safe reading of a typo.
    return std::min(best, parse_simd_level(cap).value_or(SimdLevel::kPortable));
  }();
  return level;
}

std::string_view simd_level_name(SimdLevel level) {
  switch (level) {
    case SimdLevel::kPortable:
      return "portable";
    case SimdLevel::kSse2:
      return "sse2";
    case SimdLevel::kAvx2:
      return "avx2";
  }
  return "portable";
}

std::optional<SimdLevel> parse_simd_level(std::string_view name) {
  for (const SimdLevel level : {SimdLevel::kPortable, SimdLevel::kSse2, SimdLevel::kAvx2})
    if (name == simd_level_name(level)) return level;
  return std::nullopt;
}

}  // namespace ndr
