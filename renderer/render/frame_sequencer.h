#pragma once
// FrameSequencer: the reorder buffer between frames rendered in parallel and a consumer that
// needs them in order (a video encoder). Workers put() frame i (0-based position in the
// animation's selection) whenever it is done; the consumer take()s 0, 1, 2, … in order.
//
// It is bounded: put(i) waits while i ≥ next + capacity (next: the first frame not yet taken), so
// at most `capacity` finished frames wait in memory. That cannot deadlock for any capacity ≥ 1:
// the worker holding frame `next` never waits, and parallel_for hands out positions in
// increasing order, so every position below a waiting one is being rendered or is already here.
//
// close(): no more frames will come (the render ended, finished or cancelled); take() returns what
// is still in order, then nullopt. abort(): the consumer failed; put() and take() return at once
// (put() returns false, so the worker can stop).

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

namespace ndr {

class FrameSequencer {
 public:
  using Pixels = std::vector<std::uint8_t>;

  FrameSequencer(std::size_t count, std::size_t capacity);

  // Waits for room, then stores frame `index`. false (and the frame dropped) after abort().
  bool put(std::size_t index, Pixels pixels);
  // The next frame in order, waiting for it; nullopt once every frame was taken, or after close()
  // when the next one never came, or after abort().
  std::optional<Pixels> take();

  void close();
  void abort();

  std::size_t taken() const;

 private:
  const std::size_t count_;
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::size_t, Pixels> waiting_;
  std::size_t next_ = 0;
  bool closed_ = false;
  bool aborted_ = false;
};

}  // namespace ndr
