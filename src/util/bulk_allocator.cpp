#include "util/bulk_allocator.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <unordered_map>

#include "util/sanitizers.h"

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
constexpr size_t kCacheBytes = kAddressSanitizer ? 0 : size_t(1) << 30;

// Blocks from kCachedBlock up to a huge page are mapped with their pages
// populated at once (one system call instead of a fault per 4 KB page:
// `render --example tornado` took 4,200 page faults, half of them filling
// the generators' fresh parts, at several microseconds each on the
// project's virtual machines). Under AddressSanitizer they stay heap
// blocks, which it watches.
constexpr bool kPopulateMedium = !kAddressSanitizer;

bool populated(size_t rounded) { return kPopulateMedium && rounded < kHugePage; }

void* allocate_block(size_t rounded, size_t align) {
  if (populated(rounded)) {
    void* p = mmap(nullptr, rounded, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return p;
  }
  void* p = std::aligned_alloc(align, rounded);
  if (p == nullptr) throw std::bad_alloc();
  // A hint: without transparent huge pages it changes nothing.
  if (align == kHugePage) madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

void free_block(void* p, size_t rounded) noexcept {
  if (populated(rounded))
    munmap(p, rounded);
  else
    std::free(p);
}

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
      free_block(it->second, it->first);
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
  void* p = allocate_block(rounded, align);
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
    free_block(p, size);
    return;
  }
  c.free_blocks.emplace(size, p);
  c.cached += size;
}

}  // namespace refsplat
