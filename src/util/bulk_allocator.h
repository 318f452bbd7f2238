// An allocator for the large tables of plain structs a frame builds (the
// DrawList's vertices, the generators' per-chunk parts): std::allocator,
// with two differences that only change speed.
//  - resize() leaves new elements uninitialised, so that a bulk append can
//    be filled in parallel, each page first touched by the thread filling it.
//  - Blocks of 2 MB and more are 2 MB aligned and advised as transparent huge
//    pages (madvise; a hint the kernel may ignore); blocks from 64 KB up to
//    that are mapped with their pages populated in one system call. First
//    touches of fresh 4 KB pages measured a quarter to a third of a tornado
//    frame on the project's virtual machines; huge pages cut the tornado
//    scenes' frames by 1.2-1.6x, populated medium blocks `render --example
//    tornado` by 3-5 % (docs/performance.md).
#pragma once

#include <cstddef>
#include <new>
#include <utility>

namespace refsplat {

// The blocks behind BulkAllocator (bulk_allocator.cpp): operator new below
// 64 KB, populated mappings below 2 MB, 2 MB aligned and advised as huge
// pages from there on.
void* bulk_allocate(size_t bytes);
void bulk_free(void* p, size_t bytes) noexcept;
// Freed blocks of 64 KB and more are kept for reuse, up to 1 GiB, so that a
// frame's chunks and an animation's frames do not fault their pages in
// afresh; this gives them back to the system now.
void bulk_release_cached() noexcept;
// The bytes kept now, and at most (1 GiB; 0 under AddressSanitizer, where
// nothing is kept).
size_t bulk_cached_bytes() noexcept;
size_t bulk_cache_limit() noexcept;

template <class T>
struct BulkAllocator {
  using value_type = T;

  BulkAllocator() noexcept = default;
  template <class U>
  BulkAllocator(const BulkAllocator<U>&) noexcept {}

  T* allocate(size_t n) {
    if (n > size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(bulk_allocate(n * sizeof(T)));
  }
  void deallocate(T* p, size_t n) noexcept { bulk_free(p, n * sizeof(T)); }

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
