#pragma once
// advise_huge_pages: asks the kernel to back a big, not yet touched allocation with transparent
// huge pages (2 MiB on x86-64) instead of 4 KiB ones.
//
// Why: every first touch of a 4 KiB page is a page fault, and on the virtual machines the
// renderer runs on a fault costs microseconds. A 20-cube's mesh, projected vertices and binned
// strokes are some 400 MB, about 100 000 faults: half of make_hypercube's time and a tenth of
// binning's were faults. With huge pages they are 512 times fewer (the
// kernel still zeroes the memory, now 2 MiB at a time).
//
// Linux only, and only where THP is "madvise" or "always" (/sys/kernel/mm/transparent_hugepage/
// enabled; Debian's default is madvise): elsewhere, or if the kernel refuses, nothing happens and
// the pages are ordinary ones. Only the whole 2 MiB blocks inside [data, data + bytes) are
// advised, so neighbouring allocations are untouched. Call it before the memory is first written:
// pages already touched stay small.

#include <cstddef>

namespace ndr {

// A transparent huge page on x86-64 and arm64.
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
// Below this many bytes nothing is advised by default: a few huge pages would gain nothing.
inline constexpr std::size_t kHugePageMinBytes = std::size_t{8} << 20;

// Nothing when bytes < at_least (the framebuffer's planes, aligned to kHugePageBytes, ask from
// one huge page on).
void advise_huge_pages(const void* data, std::size_t bytes,
                       std::size_t at_least = kHugePageMinBytes);

// Touches every page of [data, data + bytes) once (writes a zero byte to each 4 KiB page), on up
// to `threads` threads (≤ 0: every core): a big allocation's page faults — on a virtual machine,
// the host's too — are then shared among the threads instead of taken one by one by the serial
// zero-fill of a std::vector's resize that follows (which then only writes memory). For storage
// a std::allocator has allocated but whose objects are not yet constructed (reserve): raw bytes,
// which the resize then overwrites.
void touch_pages(void* data, std::size_t bytes, int threads);

}  // namespace ndr
