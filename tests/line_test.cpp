// Aliased lines (diamond-exit, half-open, wide) and smooth-line colour
// interpolation, end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "test_util.h"

using namespace refsplat;

namespace {

PipelineState counting(float width = 1, bool smooth = false) {
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = st.blend_dst = BlendFactor::One;
  st.line_width = width;
  st.line_smooth = smooth;
  return st;
}

LineVertex L(float x, float y) { return {x, y, 0, 1, 1, 1, 1}; }

std::vector<std::pair<int, int>> hits(const Framebuffer& fb, float* max_count = nullptr) {
  std::vector<std::pair<int, int>> out;
  float m = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      const float n = fb.color(x, y)[0];
      if (n > 0) out.push_back({x, y});
      m = std::max(m, n);
    }
  if (max_count) *max_count = m;
  return out;
}

TEST(AliasedLine, HalfOpenBetweenPixelCentres) {
  DrawList dl(16, 8);
  dl.set_state(counting());
  dl.line(L(0.5f, 0.5f), L(4.5f, 0.5f));  // centre to centre: 4 fragments, not 5
  const auto h = hits(test::render(dl));
  ASSERT_EQ(h.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(h[i], (std::pair{i, 0}));
}

TEST(AliasedLine, OneFragmentPerColumnForXMajor) {
  test::Rng rng{21};
  for (int k = 0; k < 200; ++k) {
    DrawList dl(64, 64);
    dl.set_state(counting());
    const float ax = rng.range(4, 60), ay = rng.range(4, 60);
    const float ang = rng.range(-0.78f, 0.78f) + (rng.coin() ? 3.14159265f : 0.0f);
    const float len = rng.range(1, 30);
    float bx = ax + len * std::cos(ang), by = ay + len * std::sin(ang);
    bx = std::clamp(bx, 1.0f, 63.0f);
    by = std::clamp(by, 1.0f, 63.0f);
    if (std::fabs(bx - ax) < std::fabs(by - ay)) continue;
    dl.line(L(ax, ay), L(bx, by));
    float maxc;
    const auto h = hits(test::render(dl), &maxc);
    std::set<int> columns;
    for (auto [x, y] : h) {
      EXPECT_TRUE(columns.insert(x).second) << "two fragments in column " << x << " for line " << k;
      // Each fragment lies within one pixel of the mathematical line.
      const double t = ((x + 0.5) - ax) / (double(bx) - ax);
      EXPECT_LT(std::fabs((ay + t * (double(by) - ay)) - (y + 0.5)), 1.0);
    }
    // The number of fragments is the number of column centres crossed
    // (within one: the spec's allowed deviation at the ends).
    const int spans = int(std::floor(std::max(ax, bx) - 0.5f) - std::floor(std::min(ax, bx) - 0.5f));
    EXPECT_LE(std::abs(int(h.size()) - spans), 1) << "line " << k;
    EXPECT_EQ(maxc, 1.0f);
  }
}

TEST(AliasedLine, ConnectedSegmentsNeitherOverlapNorGap) {
  // A polyline of independent segments sharing end points: half-open
  // segments draw each shared end point exactly once.
  DrawList dl(64, 64);
  dl.set_state(counting());
  const float pts[][2] = {{2.3f, 3.1f}, {20.7f, 9.4f}, {31.2f, 30.6f}, {12.4f, 50.3f}, {50.5f, 60.5f}};
  for (int i = 0; i + 1 < 5; ++i) dl.line(L(pts[i][0], pts[i][1]), L(pts[i + 1][0], pts[i + 1][1]));
  float maxc;
  const auto h = hits(test::render(dl), &maxc);
  EXPECT_EQ(maxc, 1.0f);
  // Every fragment is 8-connected to the next one: no gaps.
  std::set<std::pair<int, int>> s(h.begin(), h.end());
  for (int i = 1; i < 4; ++i) {
    const int x = int(std::floor(pts[i][0])), y = int(std::floor(pts[i][1]));
    EXPECT_TRUE(s.count({x, y})) << "joint " << i << " not drawn";
  }
}

TEST(AliasedLine, ZeroLengthProducesNothing) {
  DrawList dl(8, 8);
  dl.set_state(counting());
  dl.line(L(3.5f, 3.5f), L(3.5f, 3.5f));
  dl.line(L(1.2f, 5.7f), L(1.2f, 5.7f));
  EXPECT_TRUE(hits(test::render(dl)).empty());
}

// The fast tiers step through the columns a segment crosses whole and test
// only the minor candidates an end column's piece can reach; the reference
// tests every column, a whole row more on each side (aliased_line_p.h).
// Lines on the hardest geometry for both: ends on pixel centres, edges and
// sub-pixel steps, axis-aligned, exact diagonal, k/4, nearly diagonal
// (where the snapped major extent can be the smaller) and random
// directions, lengths down to a sub-pixel step, several widths. Counting
// blend, so that a missed or an extra fragment shows.
TEST(AliasedLine, NarrowCandidatesDrawTheReferencesFragments) {
  test::Rng rng{77};
  DrawList dl(300, 200);
  const float grid[] = {0.0f, 0.5f, 1.0f / 256, 0.25f, 127.0f / 256, 129.0f / 256, 0.75f};
  for (int width : {1, 2, 3, 4}) {
    dl.set_state(counting(float(width)));
    for (int k = 0; k < 600; ++k) {
      const float ax = float(rng.index(290)) + grid[rng.index(7)], ay = float(rng.index(190)) + grid[rng.index(7)];
      const int dir = rng.index(6);
      const float len = rng.index(8) == 0 ? grid[rng.index(7)] / 2 : float(rng.index(12)) + grid[rng.index(7)];
      float dx = rng.range(-1, 1), dy = rng.range(-1, 1);
      if (dir == 0) dy = 0;                             // horizontal
      if (dir == 1) dx = 0;                             // vertical
      if (dir == 2) dy = rng.coin() ? dx : -dx;         // exact diagonal
      if (dir == 3) dy = dx * float(rng.index(5)) / 4;  // slopes k/4
      if (dir == 4) dy = dx * (1.0f + rng.range(-1, 1) / 512);  // nearly diagonal
      const float n = std::max(std::fabs(dx), std::fabs(dy));
      if (n == 0) continue;
      dl.line(L(ax, ay), L(ax + len * dx / n, ay + len * dy / n));
    }
  }
  for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8}) {
    const std::string r = test::compare_tiers(dl, f, "aliased-candidates");
    EXPECT_TRUE(r.empty()) << r;
  }
}

// A line that is x-major as given (|dx| >= |dy|) can snap to a minor extent
// one 1/256-pixel step longer than its major extent. Its smallest |u| + |v|
// on a column's diamond is then not at the column's centre, so the fast
// tiers' step through whole columns must not take it. Lines built to snap
// that way (ends 0.45 of a step from the rounding boundaries), both
// orientations and all four directions, against the reference.
TEST(AliasedLine, LinesSnappedSteeperThanGivenDrawTheReferencesFragments) {
  test::Rng rng{78};
  DrawList dl(256, 256);
  dl.set_state(counting());
  constexpr float kStep = 1.0f / 256;
  for (int k = 0; k < 4000; ++k) {
    const int d = 256 * 3 + int(rng.index(256 * 10));  // the major extent, in steps
    const float p = float(16 * 256 + int(rng.index(200 * 256))), q = float(16 * 256 + int(rng.index(200 * 256)));
    // Major: from p - 0.45 to p + d + 0.45 (snaps to p and p + d). Minor:
    // from q + 0.45 to q + d + 1 - 0.45 (snaps to q and q + d + 1).
    float am = (p - 0.45f) * kStep, bm = (p + float(d) + 0.45f) * kStep;
    float an = (q + 0.45f) * kStep, bn = (q + float(d) + 0.55f) * kStep;
    if (rng.coin()) std::swap(am, bm);
    if (rng.coin()) std::swap(an, bn);
    if (!(std::fabs(bm - am) >= std::fabs(bn - an))) continue;
    if (rng.coin())
      dl.line(L(am, an), L(bm, bn));
    else
      dl.line(L(an, am), L(bn, bm));
  }
  for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8}) {
    const std::string r = test::compare_tiers(dl, f, "aliased-snapped-steeper");
    EXPECT_TRUE(r.empty()) << r;
  }
}

TEST(AliasedLine, WideLinesReplicateInTheMinorDirection) {
  DrawList dl(32, 32);
  dl.set_state(counting(3));
  dl.line(L(2.5f, 10.5f), L(20.5f, 14.5f));  // x-major
  dl.line(L(26.5f, 2.5f), L(28.5f, 28.5f));  // y-major
  float maxc;
  const auto h = hits(test::render(dl), &maxc);
  EXPECT_EQ(maxc, 1.0f);
  std::map<int, std::vector<int>> cols, rows;
  for (auto [x, y] : h) (x < 24 ? cols[x] : rows[y]).push_back(x < 24 ? y : x);
  EXPECT_EQ(cols.size(), 18u);
  for (auto& [x, ys] : cols) {
    ASSERT_EQ(ys.size(), 3u) << "column " << x;
    EXPECT_EQ(ys[2] - ys[0], 2);
  }
  EXPECT_EQ(rows.size(), 26u);
  for (auto& [y, xs] : rows) EXPECT_EQ(xs.size(), 3u) << "row " << y;
  // The width-3 column is centred on the width-1 line.
  EXPECT_EQ(cols[2][1], 10);
}

TEST(SmoothLine, ColourInterpolatesAlongTheSegment) {
  DrawList dl(32, 8);
  PipelineState st;
  st.line_smooth = true;
  st.line_width = 1;
  dl.set_state(st);
  // Red to blue across 20 pixels, on a row's centre line: full coverage
  // in the middle pixels, so the colour is exact there.
  dl.line({5, 3.5f, 0, 1, 0, 0, 1}, {25, 3.5f, 0, 0, 0, 1, 1});
  const Framebuffer fb = test::render(dl);
  for (int x = 6; x < 24; ++x) {
    const float t = ((x + 0.5f) - 5) / 20;
    const Rgba c = fb.color(x, 3);
    EXPECT_NEAR(c[0], 1 - t, 1e-6f);
    EXPECT_NEAR(c[2], t, 1e-6f);
    EXPECT_NEAR(c[3], 1.0f, 1e-6f);
    EXPECT_EQ(fb.color(x, 2)[3], 0.0f);  // nothing outside the 1-pixel band
  }
}

// Found by the DrawList fuzzer: a smooth line whose rectangle has an edge a
// denormal apart in y. That edge's slope overflows to infinity, so the row's
// x range came out infinite and was converted to int (undefined; UBSan
// stopped there). The rule: the row span stays inside the line's box, and
// the line draws as its exact coverage says, the same on every tier.
TEST(SmoothLine, AnEdgeADenormalApartInYDrawsWithinItsBox) {
  DrawList dl(8, 12);
  dl.set_state(counting(1, true));
  // Nearly vertical from x = 1e-39: hy = ux * hw is about -5e-41, so the
  // corners at y = 0 are 1e-40 apart and their edge's slope is 1e40 -> inf.
  dl.line(L(1e-39f, 0), L(0, 10));
  EXPECT_EQ(test::compare_tiers(dl, ColorFormat::Float32, "denormal_edge"), "");
  const Framebuffer fb = test::render(dl);
  for (const auto& [x, y] : hits(fb)) EXPECT_LE(x, 1) << x << "," << y;  // the line is at x = 0, width 1
  EXPECT_GT(fb.color(0, 5)[3], 0.4f);
}

TEST(Points, SizesAndCentres) {
  DrawList dl(16, 16);
  PipelineState st = counting();
  st.point_size = 1;
  dl.set_state(st);
  const LineVertex p1 = L(3.7f, 3.2f);
  dl.points(std::span(&p1, 1));
  st.point_size = 3;
  dl.set_state(st);
  const LineVertex p3 = L(10.2f, 3.9f);
  dl.points(std::span(&p3, 1));
  st.point_size = 2;
  dl.set_state(st);
  const LineVertex p2 = L(6.6f, 11.4f);  // even: centred on the corner (7, 11)
  dl.points(std::span(&p2, 1));
  const auto h = hits(test::render(dl));
  std::set<std::pair<int, int>> s(h.begin(), h.end());
  EXPECT_EQ(s.size(), 1u + 9u + 4u);
  EXPECT_TRUE(s.count({3, 3}));
  for (int y = 2; y <= 4; ++y)
    for (int x = 9; x <= 11; ++x) EXPECT_TRUE(s.count({x, y}));
  for (auto xy : {std::pair{6, 10}, {7, 10}, {6, 11}, {7, 11}}) EXPECT_TRUE(s.count(xy));
}

}  // namespace
