// parallel_for: every index once, per-worker state without locks, cancellation, and the first
// exception rethrown after every worker has stopped.
#include <gtest/gtest.h>
#include <ndrender/core/parallel_for.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace ndr {
namespace {

TEST(ParallelFor, RunsEveryIndexOnceOnAtMostThatManyWorkers) {
  for (int threads : {1, 2, 3, 8}) {
    for (std::size_t count : {0u, 1u, 2u, 7u, 100u}) {
      std::vector<std::atomic<int>> runs(count);
      const int workers = parallel_workers(count, threads);
      EXPECT_EQ(workers, std::max<int>(1, std::min<int>(threads, static_cast<int>(count))));
      std::vector<int> per_worker(static_cast<std::size_t>(workers), 0);  // no lock: one each
      parallel_for(count, threads, nullptr, [&](std::size_t i, int worker) {
        ASSERT_GE(worker, 0);
        ASSERT_LT(worker, workers);
        ++runs[i];
        ++per_worker[static_cast<std::size_t>(worker)];
      });
      int total = 0;
      for (int n : per_worker) total += n;
      EXPECT_EQ(total, static_cast<int>(count)) << threads << " " << count;
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(runs[i].load(), 1) << i;
    }
  }
}

TEST(ParallelFor, ZeroThreadsMeansEveryCore) {
  EXPECT_EQ(parallel_workers(1000, 0), std::min(1000, hardware_threads()));
}

TEST(ParallelFor, CancelStopsNewIndices) {
  std::atomic<bool> cancel{false};
  std::atomic<int> ran{0};
  parallel_for(1000, 2, &cancel, [&](std::size_t i, int) {
    ++ran;
    if (i == 10) cancel = true;
  });
  // Indices already taken when the flag was set still run: at most one more per worker.
  EXPECT_GE(ran.load(), 11);
  EXPECT_LE(ran.load(), 13);
  std::atomic<bool> already{true};
  int none = 0;
  parallel_for(10, 1, &already, [&](std::size_t, int) { ++none; });
  EXPECT_EQ(none, 0);
}

TEST(ParallelFor, FirstExceptionIsRethrownAndStopsTheRest) {
  // Every other index takes 200 µs, so that the 1 000 take 0.1 s on two workers: long enough
  // for "no new index after the throw" to show (with empty work the other worker could run every
  // index before the first one's exception is seen).
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(1000, 2, nullptr,
                            [&](std::size_t i, int) {
                              ++ran;
                              if (i == 3) throw std::runtime_error("frame 3");
                              std::this_thread::sleep_for(std::chrono::microseconds(200));
                            }),
               std::runtime_error);
  EXPECT_LT(ran.load(), 1000);
}

}  // namespace
}  // namespace ndr
