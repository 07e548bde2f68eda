// FrameSequencer: frames put in any order from many threads come out in order, at most
// `capacity` wait at once, and close()/abort() end the wait.
#include <gtest/gtest.h>
#include <ndrender/core/parallel_for.h>
#include <ndrender/render/frame_sequencer.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

namespace ndr {
namespace {

TEST(FrameSequencer, DeliversInOrderFromParallelWorkers) {
  constexpr std::size_t kCount = 200;
  constexpr std::size_t kCapacity = 3;
  FrameSequencer sequencer(kCount, kCapacity);
  std::atomic<int> waiting_peak{0};
  std::vector<std::size_t> order;
  std::thread consumer([&] {
    while (auto pixels = sequencer.take()) order.push_back((*pixels)[0]);
  });
  // Uneven work so that frames finish out of order; 4 workers, capacity 3 (fewer than workers:
  // the bound, not the worker count, limits what waits).
  parallel_for(kCount, 4, nullptr, [&](std::size_t i, int) {
    std::this_thread::sleep_for(std::chrono::microseconds((i * 7919) % 300));
    ASSERT_TRUE(sequencer.put(i, {static_cast<std::uint8_t>(i)}));
    const long ahead = static_cast<long>(i) - static_cast<long>(sequencer.taken()) + 1;
    waiting_peak = std::max(waiting_peak.load(), static_cast<int>(ahead));
  });
  sequencer.close();
  consumer.join();
  ASSERT_EQ(order.size(), kCount);
  for (std::size_t i = 0; i < kCount; ++i) EXPECT_EQ(order[i], i % 256) << "position " << i;
  // put(i) returns only once i < taken + capacity.
  EXPECT_LE(waiting_peak.load(), static_cast<int>(kCapacity) + 1);
}

TEST(FrameSequencer, CloseEndsAtTheFirstGap) {
  FrameSequencer sequencer(5, 5);
  ASSERT_TRUE(sequencer.put(0, {0}));
  ASSERT_TRUE(sequencer.put(2, {2}));  // frame 1 never comes (a cancelled render)
  sequencer.close();
  EXPECT_TRUE(sequencer.take().has_value());
  EXPECT_FALSE(sequencer.take().has_value());
  EXPECT_EQ(sequencer.taken(), 1u);
}

TEST(FrameSequencer, AbortReleasesAWaitingProducer) {
  FrameSequencer sequencer(10, 1);
  ASSERT_TRUE(sequencer.put(0, {0}));
  std::atomic<bool> returned{false};
  bool accepted = true;
  std::thread producer([&] {
    accepted = sequencer.put(1, {1});  // waits: capacity 1 and frame 0 not taken
    returned = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(returned.load());
  sequencer.abort();  // the consumer failed
  producer.join();
  EXPECT_FALSE(accepted);
  EXPECT_FALSE(sequencer.take().has_value());
}

}  // namespace
}  // namespace ndr
