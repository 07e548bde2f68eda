#include <ndrender/core/parallel_for.h>

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ndr {

int hardware_threads() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int parallel_workers(std::size_t count, int threads) {
  const std::size_t wanted = static_cast<std::size_t>(threads > 0 ? threads : hardware_threads());
  return static_cast<int>(std::max<std::size_t>(1, std::min(wanted, count)));
}

void parallel_for(std::size_t count, int threads, const std::atomic<bool>* cancel,
                  const std::function<void(std::size_t index, int worker)>& fn) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards error
  std::exception_ptr error;
  auto work = [&](int worker) {
    while (!failed.load() && !(cancel && cancel->load())) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        fn(i, worker);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const int workers = parallel_workers(count, threads);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(workers - 1));
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ndr
