#include <ndrender/core/error.h>
#include <ndrender/render/frame_sequencer.h>

#include <algorithm>

namespace ndr {

FrameSequencer::FrameSequencer(std::size_t count, std::size_t capacity)
    : count_(count), capacity_(std::max<std::size_t>(1, capacity)) {}

bool FrameSequencer::put(std::size_t index, Pixels pixels) {
  std::unique_lock lock(mutex_);
  NDR_DCHECK(index >= next_ && index < count_ && !waiting_.count(index));
  changed_.wait(lock, [&] { return aborted_ || index < next_ + capacity_; });
  if (aborted_) return false;
  waiting_.emplace(index, std::move(pixels));
  changed_.notify_all();
  return true;
}

std::optional<FrameSequencer::Pixels> FrameSequencer::take() {
  std::unique_lock lock(mutex_);
  changed_.wait(
      lock, [&] { return aborted_ || next_ >= count_ || waiting_.count(next_) != 0 || closed_; });
  if (aborted_ || next_ >= count_) return std::nullopt;
  const auto it = waiting_.find(next_);
  if (it == waiting_.end()) return std::nullopt;  // closed before this frame came
  Pixels pixels = std::move(it->second);
  waiting_.erase(it);
  ++next_;
  changed_.notify_all();
  return pixels;
}

void FrameSequencer::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

void FrameSequencer::abort() {
  std::lock_guard lock(mutex_);
  aborted_ = true;
  waiting_.clear();
  changed_.notify_all();
}

std::size_t FrameSequencer::taken() const {
  std::lock_guard lock(mutex_);
  return next_;
}

}  // namespace ndr
