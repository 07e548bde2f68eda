#include "core/huge_pages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ndr {

void advise_huge_pages(const void* data, std::size_t bytes, std::size_t at_least) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (!data || bytes < at_least) return;
  constexpr std::uintptr_t kHuge = kHugePageBytes;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end <= begin) return;
  // A refusal (EINVAL where THP is compiled out, …) leaves ordinary pages: nothing to report.
  (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
  (void)at_least;
#endif
}

}  // namespace ndr
