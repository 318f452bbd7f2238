// The memory limit (util/memory_limit.h): sizes as people write them, and a
// request over the limit refused with its size and the limit named.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "raster/framebuffer.h"
#include "splat/kernels.h"
#include "splat/vector_icons.h"
#include "util/bulk_allocator.h"
#include "util/memory_limit.h"
#include "volume/procedural.h"

namespace refsplat {
namespace {

// Sets REFSPLAT_MEMORY_LIMIT for one test and restores it after.
class ScopedLimit {
 public:
  explicit ScopedLimit(const char* v) {
    if (const char* old = std::getenv("REFSPLAT_MEMORY_LIMIT")) old_ = old, had_ = true;
    ::setenv("REFSPLAT_MEMORY_LIMIT", v, 1);
  }
  ~ScopedLimit() {
    if (had_)
      ::setenv("REFSPLAT_MEMORY_LIMIT", old_.c_str(), 1);
    else
      ::unsetenv("REFSPLAT_MEMORY_LIMIT");
  }

 private:
  std::string old_;
  bool had_ = false;
};

TEST(MemoryLimit, SizesParseWithBinarySuffixes) {
  EXPECT_EQ(parse_memory_size("1048576"), 1048576u);
  EXPECT_EQ(parse_memory_size("512M"), 512ull << 20);
  EXPECT_EQ(parse_memory_size("8G"), 8ull << 30);
  EXPECT_EQ(parse_memory_size("8GiB"), 8ull << 30);
  EXPECT_EQ(parse_memory_size("2t"), 2ull << 40);
  EXPECT_EQ(parse_memory_size("3kb"), 3ull << 10);
  for (const char* bad : {"", "0", "-1", "G", "1.5G", "8X", "8G ", "99999999999999999999", "20000000000T"})
    EXPECT_FALSE(parse_memory_size(bad)) << bad;
}

TEST(MemoryLimit, RequestsOverTheLimitAreRefusedByName) {
  const ScopedLimit limit("1M");
  EXPECT_NO_THROW(check_memory(1 << 20, "exactly the limit"));
  try {
    check_memory((1 << 20) + 1.0, "one byte more");
    FAIL() << "not refused";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("one byte more needs 1.0 MiB, over the memory limit of 1.0 MiB", 0), 0u) << e.what();
  }
  EXPECT_THROW(check_memory(1e30, "huge"), std::runtime_error);
  EXPECT_THROW(check_memory(std::numeric_limits<double>::quiet_NaN(), "NaN"), std::runtime_error);
  // The places that allocate by the user's numbers check before allocating.
  EXPECT_THROW(Framebuffer(1024, 1024, ColorFormat::Float32), std::runtime_error);  // 20 MiB
  EXPECT_NO_THROW(Framebuffer(64, 64, ColorFormat::Float32));
  EXPECT_THROW(procedural_volume("tornado", 64, 0.0), std::runtime_error);  // 6 MiB
}

// Found by the bad-input catalogue: an icon table of 1024^2 texels x 256
// foreshortening rows x 256 phases (2 TiB) was accepted and built for
// minutes. The rule: a table over the limit is refused before it is made.
TEST(MemoryLimit, AnIconTableOverTheLimitIsRefusedBeforeItIsBuilt) {
  const ScopedLimit limit("16G");
  IconTableParams p;
  p.resolution = 1024;
  p.foreshortening = 256;
  p.phases = 256;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    IconTable(Kernel(KernelKind::CrawfisMax), p, IconTextureKind::IconsAndFootprint);
    FAIL() << "not refused";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("an icon table of 256 x 256 textures of 1024^2 texels needs 2.0 TiB", 0), 0u)
        << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
}

TEST(MemoryLimit, AMalformedLimitIsAnErrorNotTheDefault) {
  const ScopedLimit limit("lots");
  EXPECT_THROW(memory_limit_bytes(), std::runtime_error);
}

}  // namespace
}  // namespace refsplat

namespace refsplat {

// The bulk blocks kept for reuse (util/bulk_allocator.h): a block freed is
// handed out again for a request of its size (up to twice it), and before a
// fresh block is allocated as many bytes are given back, smallest first, as
// it takes, so that the cache never raises the peak and a small miss does
// not drop the large blocks.
TEST(BulkBlocks, AreReusedAndNeverHeldBesideAFreshBlock) {
  if (bulk_cache_limit() == 0) GTEST_SKIP() << "AddressSanitizer: nothing is kept";
  bulk_release_cached();
  const size_t kb = size_t(1) << 10, mb = size_t(1) << 20;
  void* a = bulk_allocate(3 * mb);
  static_cast<char*>(a)[0] = 1;
  bulk_free(a, 3 * mb);
  EXPECT_EQ(bulk_cached_bytes(), 4 * mb);  // rounded to huge pages
  void* b = bulk_allocate(3 * mb + 1);
  EXPECT_EQ(b, a);
  EXPECT_EQ(bulk_cached_bytes(), 0u);
  bulk_free(b, 3 * mb + 1);
  // 320 KB blocks (rounded to 64 KB): the 4 MB one is more than twice that,
  // so it is given back for the first of them.
  void* d = bulk_allocate(300 * kb);
  void* d2 = bulk_allocate(300 * kb);
  EXPECT_EQ(bulk_cached_bytes(), 0u);
  void* c = bulk_allocate(9 * mb);
  bulk_free(d, 300 * kb);
  bulk_free(d2, 300 * kb);
  bulk_free(c, 9 * mb);
  EXPECT_EQ(bulk_cached_bytes(), 640 * kb + 10 * mb);
  // A 128 KB miss gives back one 320 KB block, not the 10 MB one.
  void* g = bulk_allocate(128 * kb);
  EXPECT_EQ(bulk_cached_bytes(), 320 * kb + 10 * mb);
  bulk_free(g, 128 * kb);
  EXPECT_EQ(bulk_cached_bytes(), 448 * kb + 10 * mb);
  // Blocks under 64 KB are not kept.
  void* e = bulk_allocate(1000);
  bulk_free(e, 1000);
  EXPECT_EQ(bulk_cached_bytes(), 448 * kb + 10 * mb);
  bulk_release_cached();
  EXPECT_EQ(bulk_cached_bytes(), 0u);
}

// Blocks from 64 KB up to a huge page arrive with their pages present
// (mapped populated), so that filling them takes no page fault per 4 KB;
// huge-page blocks are left to the kernel's huge pages. Each size is asked
// for 32 times over (62 MB at the largest), more than any heap memory the
// process has touched and freed before could serve.
TEST(BulkBlocks, MediumBlocksArriveWithTheirPagesPresent) {
  if (bulk_cache_limit() == 0) GTEST_SKIP() << "AddressSanitizer: medium blocks are heap blocks";
  bulk_release_cached();
  const size_t kb = size_t(1) << 10, page = size_t(sysconf(_SC_PAGESIZE));
  for (const size_t bytes : {64 * kb, 320 * kb, 1984 * kb}) {
    std::vector<void*> blocks;
    size_t pages = 0, present = 0;
    for (int i = 0; i < 32; ++i) {
      void* p = bulk_allocate(bytes);
      blocks.push_back(p);
      ASSERT_EQ(reinterpret_cast<uintptr_t>(p) % page, 0u);
      std::vector<unsigned char> resident((bytes + page - 1) / page);
      ASSERT_EQ(mincore(p, bytes, resident.data()), 0);
      for (const unsigned char r : resident) present += r & 1;
      pages += resident.size();
    }
    EXPECT_EQ(present, pages) << bytes << " bytes";
    for (void* p : blocks) bulk_free(p, bytes);
    bulk_release_cached();
  }
}

}  // namespace refsplat
