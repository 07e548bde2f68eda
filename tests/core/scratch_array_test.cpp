#include <gtest/gtest.h>
#include <ndrender/core/huge_pages.h>
#include <ndrender/core/scratch_array.h>

#include <cstdint>

namespace ndr {
namespace {

TEST(ScratchArray, KeepsItsElementsWithinTheCapacityAndGrowsByHalf) {
  ScratchArray<std::uint32_t> a;
  EXPECT_TRUE(a.empty());
  a.resize_uninitialized(100);
  for (std::uint32_t i = 0; i < 100; ++i) a[i] = i;
  a.resize_uninitialized(40);  // smaller: the same block, the first 40 as they were
  EXPECT_EQ(a.size(), 40u);
  EXPECT_EQ(a.capacity(), 100u);
  a.resize_uninitialized(100);
  for (std::uint32_t i = 0; i < 100; ++i) ASSERT_EQ(a[i], i);
  a.resize_uninitialized(120);  // past the capacity: max(120, 150)
  EXPECT_EQ(a.capacity(), 150u);
  a.resize_uninitialized(400);  // past 3/2 of it: exactly what is asked
  EXPECT_EQ(a.capacity(), 400u);
}

TEST(ScratchArray, BigBlocksAdvisedForHugePagesHoldWhatIsWritten) {
  // 64 MiB: past kHugePageMinBytes, so the block is advised (huge_pages.h) before it is written;
  // whatever the kernel does with the advice, the memory must behave as memory.
  ScratchArray<std::uint64_t> a;
  const std::size_t n = (std::size_t{64} << 20) / sizeof(std::uint64_t);
  ASSERT_GT(n * sizeof(std::uint64_t), kHugePageMinBytes);
  a.resize_uninitialized(n);
  for (std::size_t i = 0; i < n; i += 4099) a[i] = i * 2654435761u;
  for (std::size_t i = 0; i < n; i += 4099) ASSERT_EQ(a[i], i * 2654435761u) << i;
  // Advice on memory already written keeps what it holds (advice, never a discard).
  advise_huge_pages(a.data(), n * sizeof(std::uint64_t));
  advise_huge_pages(a.data() + 1, 3 * sizeof(std::uint64_t));  // too small: left alone
  advise_huge_pages(nullptr, n);
  for (std::size_t i = 0; i < n; i += 4099) ASSERT_EQ(a[i], i * 2654435761u) << i;
}

}  // namespace
}  // namespace ndr
