// The cell schedule's reach (cell_owners_p.h): the rows and columns it gives
// a primitive from its vertices alone must hold every pixel the set-up gives
// it, or a thread that owns such a pixel would skip the primitive and the
// image would lose it. Checked on the set-up itself, on random and boundary
// values; and the choice of schedule (RasterSchedule::Auto).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "raster/cell_owners_p.h"
#include "raster/setup_functions_p.h"
#include "test_util.h"

namespace {

using refsplat::LineVertex;
using refsplat::PipelineState;
using refsplat::Vertex;
using refsplat::detail::conservative_extent;
using refsplat::detail::Extent;
using refsplat::detail::extent_margin;
using refsplat::detail::PixelRect;

// Mostly ordinary coordinates, often on pixel centres, edges and the
// snapping grid, sometimes far outside the framebuffer.
float coordinate(refsplat::test::Rng& rng, int size) {
  const float s = float(size);
  switch (rng.index(10)) {
    case 0:
      return std::floor(rng.range(-20.0f, s + 20.0f));
    case 1:
      return std::floor(rng.range(-20.0f, s + 20.0f)) + 0.5f;
    case 2:
      return std::floor(rng.range(-20.0f, s + 20.0f)) + float(rng.index(3) - 1) / 512.0f;
    case 3:
      return (rng.coin() ? 1.0f : -1.0f) * rng.range(1000.0f, 32760.0f);
    default:
      return rng.range(-20.0f, s + 20.0f);
  }
}

::testing::AssertionResult holds(const Extent& x, const Extent& y, const PixelRect& box) {
  if (box.x0 >= x.first && box.x1 <= x.last && box.y0 >= y.first && box.y1 <= y.last)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "box x " << box.x0 << ".." << box.x1 << " y " << box.y0 << ".." << box.y1
                                       << " outside reach x " << x.first << ".." << x.last << " y " << y.first << ".."
                                       << y.last;
}

TEST(CellOwners, ReachHoldsEverySetUpsBox) {
  const auto& setup = refsplat::detail::setup_functions(refsplat::RasterPath::Reference);
  refsplat::test::Rng rng{77};
  int triangles = 0, lines = 0, points = 0;
  for (int round = 0; round < 200000 && !HasFailure(); ++round) {
    const int w = 1 + rng.index(300), h = 1 + rng.index(300);
    PipelineState st;
    st.line_smooth = rng.coin();
    st.line_width = rng.coin(0.4) ? 1.0f : rng.range(0.0f, 12.0f);
    st.point_size = rng.coin(0.4) ? 1.0f : rng.range(0.0f, 12.0f);
    const std::string what = "round " + std::to_string(round);

    Vertex tv[3];
    for (Vertex& v : tv) v = {coordinate(rng, w), coordinate(rng, h), 0.5f, 1.0f, 1, 1, 1, 1, 0, 0};
    if (rng.coin(0.5))  // a splat-sized triangle
      for (int i = 1; i < 3; ++i)
        tv[i].x = tv[0].x + rng.range(-3.0f, 3.0f), tv[i].y = tv[0].y + rng.range(-3.0f, 3.0f);
    const Vertex* v[3] = {&tv[0], &tv[1], &tv[2]};
    refsplat::detail::TriangleSetup t;
    if (setup.triangle(v, tv[2], st, nullptr, w, h, 0, t)) {
      ++triangles;
      const Extent x =
          conservative_extent(std::min({tv[0].x, tv[1].x, tv[2].x}), std::max({tv[0].x, tv[1].x, tv[2].x}), 0.0f, w);
      const Extent y =
          conservative_extent(std::min({tv[0].y, tv[1].y, tv[2].y}), std::max({tv[0].y, tv[1].y, tv[2].y}), 0.0f, h);
      ASSERT_TRUE(holds(x, y, t.box)) << what << " triangle";
    }

    LineVertex lv[2];
    for (LineVertex& p : lv) p = {coordinate(rng, w), coordinate(rng, h), 0.5f, 1, 1, 1, 1};
    if (rng.coin(0.5)) lv[1].x = lv[0].x + rng.range(-3.0f, 3.0f), lv[1].y = lv[0].y + rng.range(-3.0f, 3.0f);
    const double lm = refsplat::detail::line_margin(st.line_width, st.line_smooth);
    refsplat::detail::LineSetup l;
    if (setup.line(lv[0], lv[1], st, w, h, 0, l)) {
      ++lines;
      const Extent x =
          conservative_extent(std::min(lv[0].x, lv[1].x), std::max(lv[0].x, lv[1].x), extent_margin(lm, w), w);
      const Extent y =
          conservative_extent(std::min(lv[0].y, lv[1].y), std::max(lv[0].y, lv[1].y), extent_margin(lm, h), h);
      ASSERT_TRUE(holds(x, y, l.box)) << what << (st.line_smooth ? " smooth" : " aliased") << " line, width "
                                      << st.line_width;
    }

    const double pm = refsplat::detail::point_margin(st.point_size);
    refsplat::detail::PointSetup p;
    if (setup.point(lv[0], st, w, h, 0, p)) {
      ++points;
      ASSERT_TRUE(holds(conservative_extent(lv[0].x, lv[0].x, extent_margin(pm, w), w),
                        conservative_extent(lv[0].y, lv[0].y, extent_margin(pm, h), h), p.box))
          << what << " point, size " << st.point_size;
    }
  }
  EXPECT_GT(triangles, 50000);
  EXPECT_GT(lines, 50000);
  EXPECT_GT(points, 50000);
}

TEST(CellOwners, ExtentsAtTheEdges) {
  // Inside, the reach is one pixel wider than the vertices' own pixels.
  EXPECT_EQ(conservative_extent(10.5f, 20.25f, 0.0f, 100).first, 9);
  EXPECT_EQ(conservative_extent(10.5f, 20.25f, 0.0f, 100).last, 21);
  EXPECT_EQ(conservative_extent(-0.5f, 0.5f, 0.0f, 100).first, 0);
  // Off the framebuffer: empty; far off on both sides: all of it.
  EXPECT_TRUE(conservative_extent(-50.0f, -10.0f, 1.0f, 100).empty());
  EXPECT_TRUE(conservative_extent(110.0f, 1e30f, 1.0f, 100).empty());
  const Extent all = conservative_extent(-1e30f, 1e30f, 0.0f, 100);
  EXPECT_EQ(all.first, 0);
  EXPECT_EQ(all.last, 99);
  // A margin that is not a number, or too large, reaches everything.
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(extent_margin(std::nan(""), 100), 108.0f);
  EXPECT_EQ(extent_margin(inf, 100), 108.0f);
  EXPECT_EQ(extent_margin(-1.0, 100), 108.0f);
  EXPECT_GE(double(extent_margin(0.1, 100)), 0.1);  // rounded up, never down
  const Extent wide = conservative_extent(50.0f, 50.0f, extent_margin(inf, 100), 100);
  EXPECT_EQ(wide.first, 0);
  EXPECT_EQ(wide.last, 99);
}

// Auto takes cells for more than one thread, whether each batch covers a
// small part of the image (a DrawList in the octree's order) or all of it,
// and tiles for one; and both draw the same bytes.
TEST(CellOwners, AutoTakesCellsForMoreThanOneThread) {
  using namespace refsplat;
  DrawList local(256, 256), spread(256, 256);
  PipelineState st;
  st.blend_enable = true;
  local.set_state(st);
  spread.set_state(st);
  test::Rng rng{5};
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    // local: the quads walk the image in small steps, as splats in drawing
    // order do; spread: anywhere.
    const float lx = 8.0f + float((i / 64) % 30) * 8.0f, ly = 8.0f + float((i / 1920) % 30) * 8.0f;
    const float x = lx + rng.range(0, 6), y = ly + rng.range(0, 6);
    const float sx = rng.range(0, 250), sy = rng.range(0, 250);
    auto quad = [&](DrawList& dl, float qx, float qy) {
      Vertex v[4];
      const float xs[4] = {qx, qx + 5, qx + 5, qx}, ys[4] = {qy, qy, qy + 5, qy + 5};
      for (int k = 0; k < 4; ++k) v[k] = {xs[k], ys[k], 0.5f, 1.0f, 0.2f, 0.5f, 0.8f, 0.3f, 0, 0};
      dl.quads(v);
    };
    quad(local, x, y);
    quad(spread, sx, sy);
  }
  for (const DrawList* dl : {&local, &spread}) {
    RasterOptions opt;
    opt.threads = 2;
    Framebuffer fa(256, 256), fb(256, 256), fc(256, 256);
    const RasterStats a = rasterize(*dl, fa, opt);
    EXPECT_EQ(a.schedule, RasterSchedule::Cells);
    opt.schedule = RasterSchedule::Tiles;
    const RasterStats b = rasterize(*dl, fb, opt);
    EXPECT_EQ(b.schedule, opt.schedule);
    EXPECT_TRUE(test::same_pixels(fa, fb));
    EXPECT_EQ(a.fragments, b.fragments);
    EXPECT_EQ(a.fast_path_primitives, b.fast_path_primitives);
    EXPECT_EQ(a.paired_quads, b.paired_quads);
    opt.threads = 1;
    opt.schedule = RasterSchedule::Auto;
    EXPECT_EQ(rasterize(*dl, fc, opt).schedule, RasterSchedule::Tiles);  // one thread: always tiles
    EXPECT_TRUE(test::same_pixels(fa, fc));
  }
}

}  // namespace

// The threads' rows by cost: one run of consecutive rows a thread, every
// row owned, and no thread's cost above its even share by more than twice
// the dearest row, one for each end of its run (each row counts one more
// than its cost).
TEST(CellOwners, BalancedCutsAreRunsNearTheShare) {
  using refsplat::detail::balanced_cuts;
  refsplat::test::Rng rng{11};
  for (int round = 0; round < 2000; ++round) {
    const size_t rows = 1 + rng.index(600);
    const int threads = 1 + int(rng.index(9));
    std::vector<uint64_t> cost(rows);
    const int shape = int(rng.index(4));
    for (uint64_t& c : cost)
      c = shape == 0 ? 0 : shape == 1 ? rng.index(10) : shape == 2 ? rng.index(100000) : (rng.coin() ? 0 : rng.index(1 << 30));
    const std::vector<int> cuts = balanced_cuts(cost, threads);
    ASSERT_EQ(cuts.size(), size_t(threads) + 1);
    ASSERT_EQ(cuts.front(), 0);
    ASSERT_EQ(cuts.back(), int(rows));
    uint64_t total = 0, dearest = 0;
    for (uint64_t c : cost) total += c + 1, dearest = std::max(dearest, c + 1);
    for (int t = 0; t < threads; ++t) {
      ASSERT_LE(cuts[size_t(t)], cuts[size_t(t) + 1]) << "not one run a thread";
      uint64_t load = 0;
      for (int y = cuts[size_t(t)]; y < cuts[size_t(t) + 1]; ++y) load += cost[size_t(y)] + 1;
      EXPECT_LE(load, total / uint64_t(threads) + 2 * dearest) << "thread " << t << " of " << threads;
    }
  }
  // Even costs: even runs.
  const std::vector<int> even = balanced_cuts(std::vector<uint64_t>(32, 5), 2);
  EXPECT_EQ(even[1], 16);
}

// The bands: every row in one, in order; none taller than the band height;
// every tile row's first row and every cut a band's first row, so that each
// band lies in one thread's rows and one tile row.
TEST(CellOwners, RowBandsStartAtEveryTileRowAndCut) {
  using refsplat::detail::RowBands;
  refsplat::test::Rng rng{12};
  for (int round = 0; round < 2000; ++round) {
    const int height = 1 + int(rng.index(700)), tile = 4 << rng.index(6), threads = 1 + int(rng.index(8));
    std::vector<int> cuts{0};
    for (int t = 1; t < threads; ++t) cuts.push_back(std::max(cuts.back(), int(rng.index(size_t(height) + 1))));
    cuts.push_back(height);
    const RowBands bands(height, tile, threads, 64, cuts);
    std::vector<int> starts(size_t(height) + 1, 0);
    int next = 0;
    for (int b = 0; b < bands.count(); ++b) {
      ASSERT_EQ(bands.first_row(b), next) << "band " << b;
      ASSERT_LE(bands.first_row(b), bands.last_row(b));
      ASSERT_LE(bands.last_row(b) - bands.first_row(b) + 1, 64);
      starts[size_t(bands.first_row(b))] = 1;
      next = bands.last_row(b) + 1;
    }
    ASSERT_EQ(next, height);
    for (int y = 0; y < height; y += tile) EXPECT_TRUE(starts[size_t(y)]) << "tile row at " << y;
    for (int y : cuts) {
      if (y < height) {
        EXPECT_TRUE(starts[size_t(y)]) << "cut at " << y;
      }
    }
  }
}
