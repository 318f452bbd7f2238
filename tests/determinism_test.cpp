// The determinism contract: seeded random DrawLists mixing every primitive
// kind and state render to identical bytes for any thread count, tile size,
// batch size and schedule, and the reference path equals the fast paths.
#include <gtest/gtest.h>

#include "io/image_hash.h"
#include "test_util.h"

using namespace refsplat;

namespace {

struct Config {
  int threads, tile;
  size_t batch;
};

// Every configuration on every tier against the reference tier on one
// thread; a mismatch is bisected to the first primitive that differs.
void expect_all_configs_equal(const DrawList& dl, ColorFormat format, const std::string& name) {
  RasterOptions base;
  base.threads = 1;
  base.path = RasterPath::Reference;
  base.tile_size = 64;
  const Framebuffer ref = test::render(dl, format, base);
  const Config configs[] = {
      {1, 64, 1 << 16}, {2, 64, 1 << 16}, {3, 16, 1 << 16}, {8, 8, 1 << 16},
      {2, 128, 1 << 16}, {2, 16, 7},      {8, 64, 1},       {2, 8, 100},
  };
  for (const Config& c : configs)
    for (RasterPath path : test::kAllPaths)
      for (RasterSchedule schedule : {RasterSchedule::Tiles, RasterSchedule::Cells}) {
        RasterOptions opt;
        opt.threads = c.threads;
        opt.tile_size = c.tile;
        opt.batch_primitives = c.batch;
        opt.path = path;
        opt.schedule = schedule;
        if (test::same_pixels(ref, test::render(dl, format, opt))) continue;
        ADD_FAILURE() << "threads " << c.threads << " tile " << c.tile << " batch " << c.batch << " " << to_string(path)
                      << " " << to_string(schedule) << ": " << test::compare_renders(dl, format, base, opt, name);
      }
}

TEST(Determinism, RandomStreamsFloatFramebuffer) {
  for (uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_all_configs_equal(test::random_drawlist(seed, 200, 150, 3000), ColorFormat::Float32,
                             "determinism-f32-" + std::to_string(seed));
  }
}

TEST(Determinism, RandomStreamsUnorm8Framebuffer) {
  for (uint64_t seed : {4, 5}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_all_configs_equal(test::random_drawlist(seed, 130, 170, 3000), ColorFormat::Unorm8,
                             "determinism-u8-" + std::to_string(seed));
  }
}

// The counts too: with more than one thread the tile schedule cuts a batch's
// heavy tiles into strips of rows (schedule_tiles.cpp, plan_work()), and the
// cell schedule sets up a primitive in every thread it may reach
// (schedule_cells.cpp); a tile's primitives still count once, every culled
// or paired one once, and every fragment once.
TEST(Determinism, CountsDoNotDependOnTheThreadCountOrSchedule) {
  for (uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const DrawList dl = test::random_drawlist(seed, 200, 150, 3000);
    RasterStats one;
    bool first = true;
    for (RasterSchedule schedule : {RasterSchedule::Tiles, RasterSchedule::Cells})
    for (int threads : {1, 2, 3, 8}) {
      RasterOptions opt;
      opt.threads = threads;
      opt.schedule = schedule;
      Framebuffer fb(dl.width(), dl.height(), ColorFormat::Float32);
      const RasterStats s = rasterize(dl, fb, opt);
      EXPECT_EQ(s.schedule, schedule);
      if (first) {
        one = s;
        first = false;
        EXPECT_GT(s.fragments, 0u);
        EXPECT_GT(s.fast_path_primitives, 0u);
        EXPECT_GT(s.culled, 0u);
        EXPECT_GT(s.paired_quads, 0u);
        continue;
      }
      SCOPED_TRACE(std::string(to_string(schedule)) + ", threads " + std::to_string(threads));
      EXPECT_EQ(s.primitives, one.primitives);
      EXPECT_EQ(s.culled, one.culled);
      EXPECT_EQ(s.dropped, one.dropped);
      EXPECT_EQ(s.fragments, one.fragments);
      EXPECT_EQ(s.batches, one.batches);
      EXPECT_EQ(s.fast_path_primitives, one.fast_path_primitives);
      EXPECT_EQ(s.paired_quads, one.paired_quads);
    }
  }
}

TEST(Determinism, RepeatedRunsGiveTheSameHash) {
  const DrawList dl = test::random_drawlist(9, 128, 128, 2000);
  const uint64_t h = hash_framebuffer(test::render(dl));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(hash_framebuffer(test::render(dl)), h);
}

TEST(Determinism, PathFromEnvironment) {
  ::unsetenv("REFSPLAT_RASTER_PATH");
  ::setenv("REFSPLAT_REFERENCE", "1", 1);
  EXPECT_EQ(raster_path_from_environment(), RasterPath::Reference);
  ::setenv("REFSPLAT_REFERENCE", "0", 1);
  EXPECT_EQ(raster_path_from_environment(), RasterPath::Wide);
  ::unsetenv("REFSPLAT_REFERENCE");
  EXPECT_EQ(raster_path_from_environment(), RasterPath::Wide);
  ::setenv("REFSPLAT_RASTER_PATH", "simd", 1);
  EXPECT_EQ(raster_path_from_environment(), RasterPath::Simd);
  ::setenv("REFSPLAT_RASTER_PATH", "scalar", 1);
  EXPECT_EQ(raster_path_from_environment(), RasterPath::Scalar);
  ::setenv("REFSPLAT_RASTER_PATH", "fast", 1);
  EXPECT_THROW(raster_path_from_environment(), std::invalid_argument);
  ::unsetenv("REFSPLAT_RASTER_PATH");
}

// The bisection a tier mismatch reports must point at the primitive that
// differs: ten separate quads, the second renderer drawing quad 6 in
// another colour, as a wrong kernel would.
TEST(Determinism, MismatchIsBisectedToThePrimitive) {
  DrawList dl(80, 16);
  dl.clear({{0, 0, 0, 1}, 1.0f, true, true});
  for (int q = 0; q < 10; ++q) {
    const float x0 = 8.0f * float(q) + 1, x1 = x0 + 6;
    auto v = [&](float x, float y) { return Vertex{x, y, 0.5f, 1, 0.5f, 0.5f, 0.5f, 1, 0, 0}; };
    dl.quad(v(x0, 2), v(x1, 2), v(x1, 12), v(x0, 12));
  }
  const test::Renderer plain = [](const DrawList& d) { return test::render(d); };
  const test::Renderer wrong = [](const DrawList& d) {
    DrawList m = d;
    if (m.vertices().size() >= 28)
      for (int k = 24; k < 28; ++k) m.mutable_vertices()[size_t(k)].g = 1.0f;
    return test::render(m);
  };
  EXPECT_EQ(test::compare_renderers(dl, plain, plain, "bisect-same"), "");
  const std::string r = test::compare_renderers(dl, plain, wrong, "bisect");
  EXPECT_NE(r.find("primitive 6 (command 1, Quads #6)"), std::string::npos) << r;
  EXPECT_EQ(test::drawlist_prefix(dl, 4).primitive_count(), 8u);  // four quads, two triangles each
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
