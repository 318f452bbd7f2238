// Smooth-line coverage against an independent exact computation in double
// precision (the rectangle clipped against the pixel square, shoelace area),
// and that reference against supersampling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "raster/line_coverage.h"
#include "test_util.h"

using namespace refsplat;

namespace {

struct D2 {
  double x, y;
};

// Area of the rectangle of segment (a, b), width w, inside pixel (px, py).
double reference_coverage(double ax, double ay, double bx, double by, double w, int px, int py) {
  const double dx = bx - ax, dy = by - ay, len = std::hypot(dx, dy);
  const double ux = dx / len, uy = dy / len, hx = -uy * w / 2, hy = ux * w / 2;
  // The rectangle, counter-clockwise.
  std::vector<D2> rect = {{ax - hx, ay - hy}, {bx - hx, by - hy}, {bx + hx, by + hy}, {ax + hx, ay + hy}};
  if ((rect[1].x - rect[0].x) * (rect[2].y - rect[0].y) - (rect[2].x - rect[0].x) * (rect[1].y - rect[0].y) < 0)
    std::swap(rect[1], rect[3]);
  // Clip it by the pixel square's four half-planes.
  auto clip = [](const std::vector<D2>& in, int axis, double bound, bool keep_below) {
    std::vector<D2> out;
    for (size_t i = 0; i < in.size(); ++i) {
      const D2 p = in[i], q = in[(i + 1) % in.size()];
      const double vp = axis == 0 ? p.x : p.y, vq = axis == 0 ? q.x : q.y;
      const bool ip = keep_below ? vp <= bound : vp >= bound, iq = keep_below ? vq <= bound : vq >= bound;
      if (ip) out.push_back(p);
      if (ip != iq) {
        const double t = (bound - vp) / (vq - vp);
        out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
      }
    }
    return out;
  };
  std::vector<D2> poly = clip(rect, 0, px, false);
  poly = clip(poly, 0, px + 1.0, true);
  poly = clip(poly, 1, py, false);
  poly = clip(poly, 1, py + 1.0, true);
  double a = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const D2 p = poly[i], q = poly[(i + 1) % poly.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return std::fabs(a) / 2;
}

double supersampled_coverage(double ax, double ay, double bx, double by, double w, int px, int py, int n) {
  const double dx = bx - ax, dy = by - ay, len = std::hypot(dx, dy), ux = dx / len, uy = dy / len;
  int hits = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = px + (i + 0.5) / n - ax, y = py + (j + 0.5) / n - ay;
      const double along = x * ux + y * uy, across = -x * uy + y * ux;
      if (along >= 0 && along <= len && std::fabs(across) <= w / 2) ++hits;
    }
  return double(hits) / (double(n) * n);
}

TEST(LineCoverage, DoubleReferenceAgreesWithSupersampling) {
  test::Rng rng{11};
  const int n = 256;
  double worst = 0;
  for (int k = 0; k < 60; ++k) {
    const double ax = rng.range(2, 6), ay = rng.range(2, 6);
    const double ang = rng.range(0, 6.2831853f), len = rng.range(0.2f, 5), w = rng.range(0.5f, 3);
    const double bx = ax + len * std::cos(ang), by = ay + len * std::sin(ang);
    for (int py = 0; py < 10; ++py)
      for (int px = 0; px < 10; ++px)
        worst = std::max(worst, std::fabs(reference_coverage(ax, ay, bx, by, w, px, py) -
                                          supersampled_coverage(ax, ay, bx, by, w, px, py, n)));
  }
  // Point sampling errs by up to about (perimeter inside the pixel) / n.
  EXPECT_LT(worst, 3.0 / n);
  std::printf("[ reference vs %dx%d supersampling: max abs difference %.2e ]\n", n, n, worst);
}

TEST(LineCoverage, FloatCoverageMatchesExactAreaWithin1e5) {
  test::Rng rng{12};
  double worst = 0;
  int pixels = 0;
  for (int k = 0; k < 4000; ++k) {
    // Mixed: random, short, near-horizontal, near-vertical, 45-degree, tiny.
    const int kind = k % 6;
    const float ax = rng.range(100, 400), ay = rng.range(100, 400);
    float ang = rng.range(0, 6.2831853f);
    if (kind == 1) ang = rng.range(-1e-4f, 1e-4f);
    if (kind == 2) ang = 1.5707964f + rng.range(-1e-4f, 1e-4f);
    if (kind == 3) ang = 0.7853982f + (rng.coin() ? 0.0f : 1.5707964f);
    const float len = kind == 4 ? rng.range(0.001f, 0.5f) : kind == 5 ? rng.range(1e-4f, 1e-2f) : rng.range(0.5f, 15);
    const float w = rng.coin() ? 1.0f : rng.range(0.3f, 4);
    const float bx = ax + len * std::cos(ang), by = ay + len * std::sin(ang);
    SmoothLineGeometry g;
    if (!make_smooth_line_geometry(ax, ay, bx, by, w, g)) continue;
    const int x0 = int(std::floor(std::min(ax, bx) - w)) - 1, x1 = int(std::floor(std::max(ax, bx) + w)) + 1;
    const int y0 = int(std::floor(std::min(ay, by) - w)) - 1, y1 = int(std::floor(std::max(ay, by) + w)) + 1;
    for (int py = y0; py <= y1; ++py)
      for (int px = x0; px <= x1; ++px) {
        const double ref = reference_coverage(ax, ay, bx, by, w, px, py);
        const double got = smooth_line_coverage(g, px, py);
        worst = std::max(worst, std::fabs(ref - got));
        ++pixels;
      }
  }
  std::printf("[ smooth-line coverage: max abs error %.2e over %d pixels ]\n", worst, pixels);
  EXPECT_LT(worst, 1e-5);
}

// The error does not grow with the line's length: lines of 10 to 23,000
// pixels (the diagonal of a 16,384^2 image) at random directions and widths,
// the pixels around 300 points along each, against the exact area.
TEST(LineCoverage, ErrorDoesNotGrowWithLength) {
  test::Rng rng{21};
  std::printf("[ smooth-line coverage by length: ");
  double worst_all = 0;
  for (double len : {10.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0, 23000.0}) {
    double worst = 0;
    for (int k = 0; k < 12; ++k) {
      const double ang = rng.range(0, 6.2831853f);
      const double cx = 8192, cy = 8192;
      const float ax = float(cx - 0.5 * len * std::cos(ang)), ay = float(cy - 0.5 * len * std::sin(ang));
      const float bx = float(cx + 0.5 * len * std::cos(ang)), by = float(cy + 0.5 * len * std::sin(ang));
      const float w = k % 2 ? 1.0f : rng.range(0.5f, 3);
      SmoothLineGeometry g;
      ASSERT_TRUE(make_smooth_line_geometry(ax, ay, bx, by, w, g));
      for (int i = 0; i <= 300; ++i) {
        const double t = i / 300.0;
        const int qx = int(std::floor(ax + t * (bx - ax))), qy = int(std::floor(ay + t * (by - ay)));
        for (int py = qy - 2; py <= qy + 2; ++py)
          for (int px = qx - 2; px <= qx + 2; ++px)
            worst = std::max(worst, std::fabs(reference_coverage(ax, ay, bx, by, w, px, py) - smooth_line_coverage(g, px, py)));
      }
    }
    std::printf("%g px %.1e; ", len, worst);
    worst_all = std::max(worst_all, worst);
  }
  std::printf("]\n");
  EXPECT_LT(worst_all, 1e-5);
  // The repro: exact 0.66370 at pixel (51, 49).
  SmoothLineGeometry g;
  ASSERT_TRUE(make_smooth_line_geometry(6417.085f, 7722.882f, 32.651f, 26.195f, 1.0f, g));
  EXPECT_NEAR(smooth_line_coverage(g, 51, 49), reference_coverage(6417.085f, 7722.882f, 32.651f, 26.195f, 1.0, 51, 49), 1e-5);
}

// Long lines through every tier: the same bits, and the exact area.
TEST(LineCoverage, LongLinesAgreeAcrossTiersAndWithTheExactArea) {
  DrawList dl(256, 256);
  dl.clear({{0, 0, 0, 0}, 1.0f, true, true});
  PipelineState st;
  st.line_smooth = true;
  st.blend_enable = true;
  st.blend_src = st.blend_dst = BlendFactor::One;
  dl.set_state(st);
  const float lines[][4] = {{-9000.3f, 40.7f, 9100.2f, 200.1f}, {128.4f, -7000.6f, 60.2f, 7000.9f}, {-3000, -2900, 3100, 3150.5f}};
  for (const auto& l : lines) dl.line(LineVertex{l[0], l[1], 0.5f, 1, 1, 1, 1}, LineVertex{l[2], l[3], 0.5f, 1, 1, 1, 1});
  EXPECT_EQ(test::compare_tiers(dl, ColorFormat::Float32, "long-lines"), "");
  const Framebuffer fb = test::render(dl);
  double worst = 0;
  for (int py = 0; py < 256; ++py)
    for (int px = 0; px < 256; ++px) {
      double want = 0;
      for (const auto& l : lines) want += reference_coverage(l[0], l[1], l[2], l[3], 1.0, px, py);
      worst = std::max(worst, std::fabs(want - fb.color(px, py)[3]));
    }
  EXPECT_LT(worst, 3e-5);  // three lines, each within 1e-5
}

TEST(LineCoverage, CoverageSumsToTheRectangleArea) {
  // Rendered additively, the alpha of all fragments adds up to length * width.
  test::Rng rng{13};
  for (int k = 0; k < 50; ++k) {
    DrawList dl(64, 64);
    PipelineState st;
    st.line_smooth = true;
    st.line_width = rng.range(0.5f, 3);
    st.blend_enable = true;
    st.blend_src = st.blend_dst = BlendFactor::One;
    dl.set_state(st);
    const float ax = rng.range(10, 54), ay = rng.range(10, 54), ang = rng.range(0, 6.2831853f);
    const float len = k < 10 ? rng.range(0.01f, 0.5f) : rng.range(0.5f, 8);
    const float bx = ax + len * std::cos(ang), by = ay + len * std::sin(ang);
    dl.line({ax, ay, 0, 1, 1, 1, 1}, {bx, by, 0, 1, 1, 1, 1});
    const Framebuffer fb = test::render(dl);
    double sum = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) sum += fb.color(x, y)[3];
    EXPECT_NEAR(sum, std::hypot(double(bx) - ax, double(by) - ay) * st.line_width, 1e-4) << "line " << k;
  }
}

TEST(LineCoverage, ZeroLengthHasNoGeometry) {
  SmoothLineGeometry g;
  EXPECT_FALSE(make_smooth_line_geometry(5, 5, 5, 5, 1, g));
  EXPECT_FALSE(make_smooth_line_geometry(5, 5, 5 + 1e-8f, 5, 1, g));
}

}  // namespace
