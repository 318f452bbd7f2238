// An allocator for the large tables of plain structs a frame builds (the
// DrawList's vertices, the generators' per-chunk parts): std::allocator,
// with two differences that only change speed.
//  - resize() leaves new elements uninitialised, so that a bulk append can
//    be filled in parallel, each page first touched by the thread filling it.
//  - Blocks of 2 MB and more are 2 MB aligned and advised as transparent huge
//    pages (madvise; a hint the kernel may ignore). First touches of fresh
//    4 KB pages measured a quarter to a third of a tornado frame on the
//    project's virtual machines; huge pages cut the tornado scenes' frames
//    by 1.2-1.6x (docs/performance.md).
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>

namespace refsplat {

template <class T>
struct BulkAllocator {
  using value_type = T;
  static constexpr size_t kHugePage = size_t(2) << 20;

  BulkAllocator() noexcept = default;
  template <class U>
  BulkAllocator(const BulkAllocator<U>&) noexcept {}

  T* allocate(size_t n) {
    if (n > size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    const size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    const size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);
    return static_cast<T*>(p);
  }

  void deallocate(T* p, size_t n) noexcept {
    if (n * sizeof(T) < kHugePage)
      ::operator delete(p);
    else
      std::free(p);
  }

  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialised: plain structs stay untouched
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <class U>
  bool operator==(const BulkAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace refsplat
