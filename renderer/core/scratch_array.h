#pragma once
// ScratchArray<T>: a resizable array whose elements are neither initialised nor kept when it
// grows, for big per-frame buffers of which every element is written before it is read.
//
// Why not std::vector: resize() value-initialises every new element, i.e. zeroes (and so
// page-faults) the whole new part on the calling thread before the worker threads overwrite it,
// and copies the old elements whenever the capacity grows. The rasteriser's binned strokes of a
// 20-cube are 100 MB and more per pass: zeroing them took a third of a second on one core, while
// the other waited. Here fresh memory is first touched where it is first written, by the threads
// that fill it.
//
// T must be trivially copyable and trivially destructible (an implicit-lifetime type, C++20
// [intro.object]: the allocation itself makes its elements exist; their values are indeterminate
// until written). Growing past the capacity frees the old block first, then allocates
// max(n, 3/2 × capacity) elements, so that a size creeping up from pass to pass reallocates a few
// times only, and the old and new blocks are never held at once. Big blocks ask for huge pages
// (huge_pages.h).

#include <ndrender/core/huge_pages.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

namespace ndr {

template <class T>
class ScratchArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
  static_assert(alignof(T) <= alignof(std::max_align_t));  // malloc's alignment

 public:
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  T& operator[](std::size_t i) { return data_.get()[i]; }
  const T& operator[](std::size_t i) const { return data_.get()[i]; }

  // n elements; their values are unspecified (those before, within the old capacity).
  void resize_uninitialized(std::size_t n) {
    if (n > capacity_) {
      const std::size_t grown = std::max(n, capacity_ + capacity_ / 2);
      data_.reset();  // before allocating: never both blocks at once
      capacity_ = 0;
      void* p = std::malloc(grown * sizeof(T));
      if (!p) throw std::bad_alloc();
      data_.reset(static_cast<T*>(p));
      capacity_ = grown;
      advise_huge_pages(p, grown * sizeof(T));  // fresh from malloc: not touched yet
    }
    size_ = n;
  }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace ndr
