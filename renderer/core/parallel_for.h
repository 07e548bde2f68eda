#pragma once
// parallel_for: the one parallel loop. fn(index, worker) runs once for every index in
// [0, count), on parallel_workers(count, threads) workers: the calling thread is worker 0, and
// each worker takes the next index as soon as it is free, so uneven items balance themselves.
// A worker's number lets the caller keep per-worker state (a framebuffer, a scratch buffer)
// without locks.
//
// Stopping: once *cancel is true (cancel may be null), or fn has thrown, no new index is
// started; the calls in flight finish. The first exception fn threw is rethrown after every
// worker has stopped. Which indices ran is the caller's to record.
//
// Why not OpenImageIO's parallel_for: it runs on a shared pool whose size is set process-wide,
// and it has no way to stop early; `--threads N` and Ctrl-C need both.

#include <atomic>
#include <cstddef>
#include <functional>

namespace ndr {

// The workers parallel_for uses: min(threads, count), at least 1; threads ≤ 0 means every core.
int parallel_workers(std::size_t count, int threads);

// The number of cores (std::thread::hardware_concurrency, at least 1).
int hardware_threads();

void parallel_for(std::size_t count, int threads, const std::atomic<bool>* cancel,
                  const std::function<void(std::size_t index, int worker)>& fn);

}  // namespace ndr
