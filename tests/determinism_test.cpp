// The determinism contract: seeded random DrawLists mixing every primitive
// kind and state render to identical bytes for any thread count, tile size
// and batch size, and the reference path equals the fast paths.
#include <gtest/gtest.h>

#include "io/image_hash.h"
#include "test_util.h"

using namespace refsplat;

namespace {

struct Config {
  int threads, tile;
  size_t batch;
  bool reference;
};

void expect_all_configs_equal(const DrawList& dl, ColorFormat format) {
  RasterOptions base;
  base.threads = 1;
  base.reference = true;
  base.tile_size = 64;
  const Framebuffer ref = test::render(dl, format, base);
  const Config configs[] = {
      {1, 64, 1 << 16, false}, {2, 64, 1 << 16, false}, {3, 16, 1 << 16, false}, {8, 8, 1 << 16, false},
      {2, 128, 1 << 16, false}, {2, 16, 7, false},      {8, 64, 1, false},       {2, 8, 100, true},
  };
  for (const Config& c : configs) {
    RasterOptions opt;
    opt.threads = c.threads;
    opt.tile_size = c.tile;
    opt.batch_primitives = c.batch;
    opt.reference = c.reference;
    const Framebuffer fb = test::render(dl, format, opt);
    EXPECT_TRUE(test::same_pixels(ref, fb)) << "threads " << c.threads << " tile " << c.tile << " batch " << c.batch
                                            << (c.reference ? " reference" : " fast") << ": first difference at "
                                            << test::first_difference(ref, fb);
  }
}

TEST(Determinism, RandomStreamsFloatFramebuffer) {
  for (uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_all_configs_equal(test::random_drawlist(seed, 200, 150, 3000), ColorFormat::Float32);
  }
}

TEST(Determinism, RandomStreamsUnorm8Framebuffer) {
  for (uint64_t seed : {4, 5}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_all_configs_equal(test::random_drawlist(seed, 130, 170, 3000), ColorFormat::Unorm8);
  }
}

TEST(Determinism, RepeatedRunsGiveTheSameHash) {
  const DrawList dl = test::random_drawlist(9, 128, 128, 2000);
  const uint64_t h = hash_framebuffer(test::render(dl));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(hash_framebuffer(test::render(dl)), h);
}

TEST(Determinism, ReferenceSwitchFromEnvironment) {
  ::setenv("REFSPLAT_REFERENCE", "1", 1);
  EXPECT_TRUE(reference_forced_by_environment());
  ::setenv("REFSPLAT_REFERENCE", "0", 1);
  EXPECT_FALSE(reference_forced_by_environment());
  ::unsetenv("REFSPLAT_REFERENCE");
  EXPECT_FALSE(reference_forced_by_environment());
}

TEST(Determinism, BadOptionsAreRejected) {
  DrawList dl(8, 8);
  Framebuffer fb(8, 8), wrong(9, 8);
  EXPECT_THROW(rasterize(dl, wrong), std::invalid_argument);
  RasterOptions opt;
  opt.tile_size = 2;
  EXPECT_THROW(rasterize(dl, fb, opt), std::invalid_argument);
  opt = {};
  opt.batch_primitives = 0;
  EXPECT_THROW(rasterize(dl, fb, opt), std::invalid_argument);
}

}  // namespace
