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

namespace {
constexpr std::string_view kLevelNames[] = {"portable", "sse2", "avx2"};  // in SimdLevel's order
}  // namespace

std::string_view simd_level_name(SimdLevel level) { return kLevelNames[static_cast<int>(level)]; }

std::optional<SimdLevel> parse_simd_level(std::string_view name) {
  for (int i = 0; i < 3; ++i)
    if (name == kLevelNames[i]) return static_cast<SimdLevel>(i);
  return std::nullopt;
}

}  // namespace ndr
