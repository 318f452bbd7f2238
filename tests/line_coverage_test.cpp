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
