// Triangle rasterization: watertightness with the top-left rule,
// perspective-correct interpolation and the provoking vertex.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_util.h"

using namespace refsplat;

namespace {

PipelineState additive() {
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = st.blend_dst = BlendFactor::One;
  return st;
}

Vertex P(float x, float y) { return Vertex{x, y, 0.5f, 1, 1, 1, 1, 1, 0, 0}; }

// Counts how often each pixel was drawn (additive white) and checks that
// every centre inside the rectangle is hit exactly once, every other never.
void expect_exact_cover(const DrawList& dl, double x0, double y0, double x1, double y1) {
  for (int threads : {1, 2}) {
    RasterOptions opt;
    opt.threads = threads;
    opt.tile_size = 16;
    const Framebuffer fb = test::render(dl, ColorFormat::Float32, opt);
    int wrong = 0;
    for (int y = 0; y < fb.height(); ++y)
      for (int x = 0; x < fb.width(); ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        const bool inside = cx > x0 && cx < x1 && cy > y0 && cy < y1;
        const float n = fb.color(x, y)[0];
        if (n != (inside ? 1.0f : 0.0f)) {
          if (wrong++ < 5) ADD_FAILURE() << "pixel " << x << "," << y << " drawn " << n << " times";
        }
      }
    EXPECT_EQ(wrong, 0);
  }
}

TEST(Triangle, JitteredMeshCoversEveryCentreExactlyOnce) {
  test::Rng rng{7};
  for (int trial = 0; trial < 20; ++trial) {
    const int nx = 2 + rng.index(9), ny = 2 + rng.index(9);
    const double x0 = 3.3, y0 = 5.7, x1 = 90.6, y1 = 70.2;
    // Grid points: interior ones jittered, some snapped onto pixel centres
    // (ties) or sub-pixel positions; boundary points stay on the boundary.
    std::vector<Vertex> pts((nx + 1) * (ny + 1));
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        double x = x0 + (x1 - x0) * i / nx, y = y0 + (y1 - y0) * j / ny;
        if (i > 0 && i < nx) x += rng.range(-0.3f, 0.3f) * (x1 - x0) / nx;
        if (j > 0 && j < ny) y += rng.range(-0.3f, 0.3f) * (y1 - y0) / ny;
        if (i > 0 && i < nx && j > 0 && j < ny && rng.coin(0.4)) {
          x = std::floor(x) + 0.5;
          y = std::floor(y) + 0.5;
        }
        pts[j * (nx + 1) + i] = P(float(x), float(y));
      }
    DrawList dl(96, 80);
    dl.set_state(additive());
    std::vector<Vertex> tris;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vertex a = pts[j * (nx + 1) + i], b = pts[j * (nx + 1) + i + 1];
        const Vertex c = pts[(j + 1) * (nx + 1) + i + 1], d = pts[(j + 1) * (nx + 1) + i];
        // Random diagonal and random winding.
        if (rng.coin()) {
          tris.insert(tris.end(), {a, b, c});
          tris.insert(tris.end(), rng.coin() ? std::initializer_list<Vertex>{a, c, d} : std::initializer_list<Vertex>{a, d, c});
        } else {
          tris.insert(tris.end(), {a, b, d});
          tris.insert(tris.end(), rng.coin() ? std::initializer_list<Vertex>{b, c, d} : std::initializer_list<Vertex>{b, d, c});
        }
      }
    dl.triangles(tris);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_exact_cover(dl, x0, y0, x1, y1);
  }
}

TEST(Triangle, PixelAlignedGridOwnsSharedEdgesOnce) {
  // Vertices on pixel centres: every interior edge passes through centres.
  DrawList dl(40, 40);
  dl.set_state(additive());
  std::vector<Vertex> quads;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const float x = 4.5f + 8 * i, y = 4.5f + 8 * j;
      quads.insert(quads.end(), {P(x, y), P(x + 8, y), P(x + 8, y + 8), P(x, y + 8)});
    }
  dl.quads(quads);
  const Framebuffer fb = test::render(dl);
  // The covered block is [4.5, 36.5): with the tie rule, centres on the left
  // and bottom (x = 4.5, y = 4.5) belong to it and those on the right / top not,
  // or the other way round; count hits and require no pixel twice and the
  // right total.
  double total = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      const float n = fb.color(x, y)[0];
      EXPECT_LE(n, 1.0f) << x << "," << y;
      total += n;
    }
  EXPECT_EQ(total, 32.0 * 32.0);
}

TEST(Triangle, PerspectiveCorrectInterpolation) {
  // A triangle whose vertices have different w: the fragment's s must equal
  // sum(l_i s_i q_i) / sum(l_i q_i) with screen-space barycentrics l_i.
  DrawList dl(64, 64);
  const Vertex v[3] = {{2, 2, 0.1f, 1.0f, 0, 0, 0, 1, 0, 0}, {60, 8, 0.5f, 0.25f, 1, 0, 0, 1, 1, 0},
                       {10, 61, 0.9f, 0.5f, 0, 1, 0, 1, 0, 1}};
  dl.triangles(v);
  const Framebuffer fb = test::render(dl);
  double worst = 0, affine_gap = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      auto edge = [&](const Vertex& a, const Vertex& b) { return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x); };
      const double area = edge(v[0], v[1]) + edge(v[1], v[2]) + edge(v[2], v[0]);
      const double l0 = edge(v[1], v[2]) / area, l1 = edge(v[2], v[0]) / area, l2 = edge(v[0], v[1]) / area;
      if (l0 < 0.01 || l1 < 0.01 || l2 < 0.01) continue;
      const double den = l0 * v[0].q + l1 * v[1].q + l2 * v[2].q;
      const double red = (l1 * v[1].q * 1.0) / den, green = (l2 * v[2].q * 1.0) / den;
      const Rgba c = fb.color(x, y);
      worst = std::max({worst, std::fabs(c[0] - red), std::fabs(c[1] - green)});
      affine_gap = std::max(affine_gap, std::fabs(red - l1));
      EXPECT_EQ(fb.depth(x, y), 1.0f);  // the depth buffer is untouched without the depth test
    }
  EXPECT_LT(worst, 2e-5);
  // The case is a real test: affine interpolation would be far off.
  EXPECT_GT(affine_gap, 0.1);
}

TEST(Triangle, DepthIsLinearInWindowSpace) {
  DrawList dl(32, 32);
  PipelineState st;
  st.depth_test = true;
  st.depth_func = CompareFunc::Always;
  dl.set_state(st);
  const Vertex v[3] = {{0, 0, 0.0f, 1.0f, 1, 1, 1, 1, 0, 0}, {64, 0, 1.0f, 0.2f, 1, 1, 1, 1, 0, 0},
                       {0, 64, 0.5f, 3.0f, 1, 1, 1, 1, 0, 0}};
  dl.triangles(v);
  const Framebuffer fb = test::render(dl);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_NEAR(fb.depth(x, y), (x + 0.5) / 64 + 0.5 * (y + 0.5) / 64, 1e-6);
}

TEST(Triangle, FlatShadingTakesTheProvokingVertex) {
  DrawList dl(16, 16);
  PipelineState st;
  st.shade_model = ShadeModel::Flat;
  dl.set_state(st);
  const Vertex q[4] = {{0, 0, 0, 1, 1, 0, 0, 1, 0, 0}, {8, 0, 0, 1, 0, 1, 0, 1, 0, 0},
                       {8, 8, 0, 1, 0, 0, 1, 1, 0, 0}, {0, 8, 0, 1, 0.5f, 0.5f, 0.5f, 1, 0, 0}};
  dl.quads(q);
  const Vertex t[3] = {{8, 8, 0, 1, 1, 0, 0, 1, 0, 0}, {16, 8, 0, 1, 0, 1, 0, 1, 0, 0}, {8, 16, 0, 1, 0, 0, 1, 1, 0, 0}};
  dl.triangles(t);
  const Framebuffer fb = test::render(dl);
  // Quad i: vertex 4i (1-based), the last one; triangle i: vertex 3i, the last.
  for (auto [x, y] : {std::pair{1, 1}, {6, 1}, {6, 6}, {1, 6}}) EXPECT_EQ(fb.color(x, y), (Rgba{0.5f, 0.5f, 0.5f, 1}));
  EXPECT_EQ(fb.color(9, 9), (Rgba{0, 0, 1, 1}));
}

TEST(Triangle, InvalidVerticesAreCulledNotDrawn) {
  DrawList dl(8, 8);
  const float nan = std::nanf("");
  const Vertex bad[9] = {{nan, 0, 0, 1, 1, 1, 1, 1, 0, 0}, {8, 0, 0, 1, 1, 1, 1, 1, 0, 0}, {0, 8, 0, 1, 1, 1, 1, 1, 0, 0},
                         {0, 0, 0, 0, 1, 1, 1, 1, 0, 0},   {8, 0, 0, 1, 1, 1, 1, 1, 0, 0}, {0, 8, 0, 1, 1, 1, 1, 1, 0, 0},
                         {0, 0, 0, 1, 1, 1, 1, 1, 0, 0},   {4, 4, 0, 1, 1, 1, 1, 1, 0, 0}, {8, 8, 0, 1, 1, 1, 1, 1, 0, 0}};
  dl.triangles(bad);  // NaN position, q = 0, zero area
  Framebuffer fb(8, 8);
  const RasterStats st = rasterize(dl, fb);
  EXPECT_EQ(st.primitives, 3u);
  EXPECT_EQ(st.culled, 3u);
  EXPECT_EQ(st.fragments, 0u);
}

}  // namespace
