#include "util/bulk_allocator.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <unordered_map>

namespace refsplat {

namespace {

constexpr size_t kHugePage = size_t(2) << 20;
// Blocks from this size on go through the cache below: the generators'
// parts (2,048 splats, 327 KB for texture splats) are this size, and glibc
// gives blocks of them back to the kernel as readily as the large ones.
constexpr size_t kCachedBlock = size_t(64) << 10;
// Freed blocks kept for reuse, at most this many bytes. A frame drawn in
// chunks (splat/frame.h) frees and allocates the same few block sizes for
// every chunk, and animations for every frame: given back to the kernel,
// each one's pages were faulted and cleared afresh, a third of a 128^3 frame
// (perf: clear_page_erms and the fault path).
// Under AddressSanitizer nothing is kept: a block reused is a block whose
// use after free it could no longer see.
#if defined(__SANITIZE_ADDRESS__)
constexpr size_t kCacheBytes = 0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr size_t kCacheBytes = 0;
#else
constexpr size_t kCacheBytes = size_t(1) << 30;
#endif
#else
constexpr size_t kCacheBytes = size_t(1) << 30;
#endif

struct BlockCache {
  std::mutex mutex;
  std::multimap<size_t, void*> free_blocks;  // by size
  std::unordered_map<void*, size_t> sizes;   // every block handed out: its size
  size_t cached = 0;

  void release_all() { release(SIZE_MAX); }
  // Gives back the smallest blocks until at least `bytes` are freed.
  void release(size_t bytes) {
    size_t freed = 0;
    while (freed < bytes && !free_blocks.empty()) {
      const auto it = free_blocks.begin();
      std::free(it->second);
      freed += it->first;
      cached -= it->first;
      free_blocks.erase(it);
    }
  }
};

BlockCache& cache() {
  static BlockCache* c = new BlockCache;  // never destroyed: blocks may be freed during exit
  return *c;
}

}  // namespace

void bulk_release_cached() noexcept {
  BlockCache& c = cache();
  std::lock_guard lock(c.mutex);
  c.release_all();
}

size_t bulk_cache_limit() noexcept { return kCacheBytes; }

size_t bulk_cached_bytes() noexcept {
  BlockCache& c = cache();
  std::lock_guard lock(c.mutex);
  return c.cached;
}

void* bulk_allocate(size_t bytes) {
  if (bytes < kCachedBlock) return ::operator new(bytes);
  const size_t align = bytes < kHugePage ? kCachedBlock : kHugePage;
  const size_t rounded = (bytes + align - 1) & ~(align - 1);
  BlockCache& c = cache();
  std::lock_guard lock(c.mutex);
  // A cached block of this size up to twice it; when there is none, as
  // many bytes are given back first as are allocated afresh, so that the
  // cache never raises the peak that the blocks once in use set.
  if (auto it = c.free_blocks.lower_bound(rounded); it != c.free_blocks.end() && it->first <= 2 * rounded) {
    void* p = it->second;
    c.cached -= it->first;
    c.sizes[p] = it->first;
    c.free_blocks.erase(it);
    return p;
  }
  c.release(rounded);
  void* p = std::aligned_alloc(align, rounded);
  if (p == nullptr) throw std::bad_alloc();
  // A hint: without transparent huge pages it changes nothing.
  if (align == kHugePage) madvise(p, rounded, MADV_HUGEPAGE);
  c.sizes[p] = rounded;
  return p;
}

void bulk_free(void* p, size_t bytes) noexcept {
  if (bytes < kCachedBlock) {
    ::operator delete(p);
    return;
  }
  BlockCache& c = cache();
  std::lock_guard lock(c.mutex);
  const auto it = c.sizes.find(p);
  const size_t size = it->second;
  c.sizes.erase(it);
  if (c.cached + size > kCacheBytes) {
    std::free(p);
    return;
  }
  c.free_blocks.emplace(size, p);
  c.cached += size;
}

}  // namespace refsplat
