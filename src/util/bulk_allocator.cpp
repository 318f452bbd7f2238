#include "util/bulk_allocator.h"

#include <sys/mman.h>

#include <cstdlib>

namespace refsplat {

namespace {
constexpr size_t kHugePage = size_t(2) << 20;
}

void* bulk_allocate(size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes);
  const size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) throw std::bad_alloc();
  madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without transparent huge pages it changes nothing
  return p;
}

void bulk_free(void* p, size_t bytes) noexcept {
  if (bytes < kHugePage)
    ::operator delete(p);
  else
    std::free(p);
}

}  // namespace refsplat
