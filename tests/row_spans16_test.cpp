// The wide tier's sixteen-row spans of a smooth line
// (smooth_row_spans16_avx512_p.h) on their own: for every row they give
// smooth_row_span()'s answer exactly, whether the row has pixels and which.
// The spans decide which pixels are computed at all, so a span that is
// short by a pixel of zero coverage would pass every image test; this
// compares them directly, on real set-ups and on corner values no set-up
// makes (signed zeros, corners on row boundaries, slopes that overflow).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "raster/fast_paths_p.h"
#include "raster/setup_functions_p.h"
#include "raster/simd_target_p.h"
#include "raster/smooth_line_row_p.h"
#include "test_util.h"

#if defined(__x86_64__)
#include "raster/avx512_p.h"

REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)
#include "raster/polygon16_avx512_p.h"
#include "raster/smooth_row_spans16_avx512_p.h"

namespace {

struct Spans16 {
  unsigned rows;
  int lo[16], hi[16];
};

Spans16 spans16(const refsplat::detail::LineSetup& l, int py, const refsplat::detail::PixelRect& r) {
  Spans16 s{};
  s.rows = refsplat::detail::row_spans16(l, py, r, s.lo, s.hi);
  return s;
}

}  // namespace

REFSPLAT_TARGET_POP()

namespace {

using refsplat::detail::LineSetup;
using refsplat::detail::PixelRect;

// Compares every row of l's box (clipped to r) in groups of sixteen, as the
// kernel asks; returns the rows that have pixels.
int expect_same_spans(const LineSetup& l, const PixelRect& r, const std::string& what) {
  int with_pixels = 0;
  for (int py0 = r.y0; py0 <= r.y1; py0 += 16) {
    const Spans16 s = spans16(l, py0, r);
    for (int k = 0; k < 16 && py0 + k <= r.y1; ++k) {
      int lo = 0, hi = -1;
      const bool want = refsplat::detail::smooth_row_span(l, py0 + k, r, lo, hi);
      const bool got = (s.rows >> k & 1u) != 0;
      EXPECT_EQ(got, want) << what << " row " << py0 + k;
      if (got && want) {
        EXPECT_EQ(s.lo[k], lo) << what << " row " << py0 + k;
        EXPECT_EQ(s.hi[k], hi) << what << " row " << py0 + k;
      }
      if (::testing::Test::HasFailure()) return with_pixels;
      with_pixels += want;
    }
  }
  return with_pixels;
}

TEST(RowSpans16, RealSetupsGiveTheScalarSpans) {
  if (!refsplat::detail::cpu_has_wide()) GTEST_SKIP() << "no AVX-512 on this CPU";
  refsplat::test::Rng rng{1616};
  refsplat::PipelineState st;
  st.line_smooth = true;
  int lines = 0, rows = 0;
  for (int round = 0; round < 40000 && !HasFailure(); ++round) {
    st.line_width = rng.coin(0.5) ? 1.0f : rng.range(0.1f, 9.0f);
    // Short lines (a line bundle's), long ones, lines along the axes and
    // ends on pixel corners, where a corner lies on a row's boundary.
    const float len = rng.coin(0.6) ? rng.range(0.0f, 4.0f) : rng.range(4.0f, 120.0f);
    const float ang = rng.coin(0.3) ? float(rng.index(8)) * 0.78539816f : rng.range(0.0f, 6.2831853f);
    float x0 = rng.range(-20.0f, 220.0f), y0 = rng.range(-20.0f, 220.0f);
    if (rng.coin(0.2)) x0 = std::floor(x0), y0 = std::floor(y0);
    if (rng.coin(0.1)) x0 = rng.coin(0.5) ? 0.0f : -0.0f;
    const refsplat::LineVertex a{x0, y0, 0.5f, 1, 1, 1, 1};
    const refsplat::LineVertex b{x0 + len * std::cos(ang), y0 + len * std::sin(ang), 0.5f, 1, 1, 1, 1};
    LineSetup l;
    if (!refsplat::detail::setup_line(a, b, st, 200, 200, 0, l)) continue;
    const PixelRect tile = rng.coin(0.5) ? l.box : PixelRect{64, 64, 127, 127};
    const PixelRect r = refsplat::detail::intersect(l.box, tile);
    if (r.empty()) continue;
    rows += expect_same_spans(l, r, "round " + std::to_string(round));
    ++lines;
  }
  EXPECT_GT(lines, 15000);
  EXPECT_GT(rows, 200000);
}

TEST(RowSpans16, AdversarialCornersGiveTheScalarSpans) {
  if (!refsplat::detail::cpu_has_wide()) GTEST_SKIP() << "no AVX-512 on this CPU";
  refsplat::test::Rng rng{1617};
  const float inf = std::numeric_limits<float>::infinity();
  const float denorm = std::numeric_limits<float>::denorm_min();
  int rows = 0, infinite = 0;
  for (int round = 0; round < 20000 && !HasFailure(); ++round) {
    LineSetup l{};
    // Corners on or next to integer rows, at +0 and -0, a denormal apart.
    for (int i = 0; i < 4; ++i) {
      const int pick = rng.index(6);
      l.corner_x[i] = pick == 0 ? 0.0f : pick == 1 ? -0.0f : rng.range(-3.0f, 20.0f);
      const float y = float(rng.index(12)) - 1.0f;
      const int py = rng.index(5);
      l.corner_y[i] = py == 0 ? y : py == 1 ? y + denorm : py == 2 ? -0.0f : rng.range(-2.0f, 12.0f);
    }
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) & 3;
      const float dy = l.corner_y[j] - l.corner_y[i];
      l.edge_slope[i] = dy != 0.0f ? (l.corner_x[j] - l.corner_x[i]) / dy : 0.0f;
      if (rng.coin(0.05)) l.edge_slope[i] = rng.coin(0.5) ? inf : -inf;
      infinite += !std::isfinite(l.edge_slope[i]);
    }
    l.box = {rng.index(4) - 4, -3, 20 + rng.index(4), 14};
    const PixelRect r = rng.coin(0.5) ? l.box : PixelRect{2, -1, 9, 30};
    rows += expect_same_spans(l, refsplat::detail::intersect(l.box, r), "round " + std::to_string(round));
  }
  EXPECT_GT(rows, 50000);
  EXPECT_GT(infinite, 1000);  // slopes that overflow: infinite x
}

}  // namespace

#endif
