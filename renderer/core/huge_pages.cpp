#include <ndrender/core/huge_pages.h>
#include <ndrender/core/parallel_for.h>

#include <algorithm>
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

void touch_pages(void* data, std::size_t bytes, int threads) {
  constexpr std::size_t kPage = 4096;
  if (!data || bytes < kHugePageMinBytes) {  // not worth a thread
    threads = 1;
  }
  unsigned char* const bytes_at = static_cast<unsigned char*>(data);
  const std::size_t chunks = (bytes + kHugePageBytes - 1) / kHugePageBytes;
  parallel_for(chunks, threads, nullptr, [&](std::size_t c, int) {
    const std::size_t end = std::min(bytes, (c + 1) * kHugePageBytes);
    for (std::size_t i = c * kHugePageBytes; i < end; i += kPage) bytes_at[i] = 0;
  });
}

}  // namespace ndr
