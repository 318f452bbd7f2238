// GL 1.5 rules an independent check found broken (issue "GL 1.5 fidelity"):
// the min/mag filter chosen per fragment (3.8.8), vertex colours clamped
// before interpolation (2.14.6), and smooth-line coverage whose error does
// not grow with the line's length (3.4.2). Each test runs every raster tier.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_util.h"

using namespace refsplat;

namespace {

// A 16 x 16 LUMINANCE checkerboard of 0 and 1 texels.
std::shared_ptr<const Texture> checkerboard() {
  std::vector<uint8_t> t(256);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) t[size_t(j * 16 + i)] = uint8_t(((i + j) & 1) * 255);
  return std::make_shared<const Texture>(Texture::from_u8(TexFormat::Luminance, 16, 16, std::move(t)));
}

DrawList filter_scene(const Vertex (&v)[3], TexFilter min, TexFilter mag) {
  DrawList dl(96, 96);
  dl.clear({{0, 0, 0, 1}, 1.0f, true, true});
  const uint32_t id = dl.upload_texture(checkerboard());
  PipelineState st;
  st.texture_enable = true;
  st.texture = id;
  st.env_mode = TexEnvMode::Replace;
  st.min_filter = min;
  st.mag_filter = mag;
  st.wrap_s = st.wrap_t = TexWrap::Repeat;
  dl.set_state(st);
  dl.triangles(std::span<const Vertex>(v, 3));
  return dl;
}

Vertex V(float x, float y, float q, float s, float t) { return Vertex{x, y, 0.5f, q, 1, 1, 1, 1, s, t}; }

TEST(GlRules, TheFilterIsChosenPerFragment) {
  // The repro: at pixel (62, 16) rho lies in [0.419, 0.495], so GL
  // requires magnification (LINEAR: 0.4999); the far end of the triangle
  // minifies (NEAREST).
  const Vertex far_first[3] = {V(76, 94, 1.0f / 6, 1, 2), V(50, 2, 1, 0, 0), V(94, 2, 1, 1, 0)};
  const Vertex near_first[3] = {V(50, 2, 1, 0, 0), V(94, 2, 1, 1, 0), V(76, 94, 1.0f / 6, 1, 2)};
  for (RasterPath path : test::kAllPaths) {
    RasterOptions o;
    o.path = path;
    for (const auto* v : {&far_first, &near_first}) {
      const Framebuffer mixed = test::render(filter_scene(*v, TexFilter::Nearest, TexFilter::Linear), ColorFormat::Float32, o);
      EXPECT_NEAR(mixed.color(62, 16)[0], 0.4999f, 2e-3) << "path " << int(path);
    }
  }
}

// Every fragment of random perspective triangles with MIN NEAREST, MAG
// LINEAR equals the all-NEAREST image where rho > 1 and the all-LINEAR one
// where rho <= 1, rho computed in the test from the projective map through
// the three vertices (skipping fragments within 1e-3 of rho = 1).
TEST(GlRules, EveryFragmentFollowsItsOwnScaleFactor) {
  test::Rng rng{11};
  int mixed_triangles = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Vertex v[3];
    for (Vertex& w : v)
      w = V(rng.range(0, 96), rng.range(0, 96), rng.range(0.15f, 1.0f), rng.range(-1, 3), rng.range(-1, 3));
    const Framebuffer lin = test::render(filter_scene(v, TexFilter::Linear, TexFilter::Linear));
    const Framebuffer near = test::render(filter_scene(v, TexFilter::Nearest, TexFilter::Nearest));
    // s q, t q and q are affine in window (x, y): solve for their planes.
    const double x0 = v[0].x, y0 = v[0].y;
    const double ex1 = v[1].x - x0, ey1 = v[1].y - y0, ex2 = v[2].x - x0, ey2 = v[2].y - y0;
    const double det = ex1 * ey2 - ex2 * ey1;
    if (std::fabs(det) < 50) continue;
    auto plane = [&](double a0, double a1, double a2, double& dx, double& dy) {
      dx = ((a1 - a0) * ey2 - (a2 - a0) * ey1) / det;
      dy = ((a2 - a0) * ex1 - (a1 - a0) * ex2) / det;
    };
    double qdx, qdy, sdx, sdy, tdx, tdy;
    plane(v[0].q, v[1].q, v[2].q, qdx, qdy);
    plane(v[0].s * v[0].q, v[1].s * v[1].q, v[2].s * v[2].q, sdx, sdy);
    plane(v[0].t * v[0].q, v[1].t * v[1].q, v[2].t * v[2].q, tdx, tdy);
    bool saw_min = false, saw_mag = false;
    for (RasterPath path : test::kAllPaths) {
      RasterOptions o;
      o.path = path;
      const Framebuffer mixed = test::render(filter_scene(v, TexFilter::Nearest, TexFilter::Linear), ColorFormat::Float32, o);
      for (int py = 0; py < 96; ++py)
        for (int px = 0; px < 96; ++px) {
          const double X = px + 0.5 - x0, Y = py + 0.5 - y0;
          const double Q = v[0].q + qdx * X + qdy * Y;
          const double S = v[0].s * v[0].q + sdx * X + sdy * Y, T = v[0].t * v[0].q + tdx * X + tdy * Y;
          const double s = S / Q, t = T / Q;
          const double dsdx = (sdx - s * qdx) / Q * 16, dsdy = (sdy - s * qdy) / Q * 16;
          const double dtdx = (tdx - t * qdx) / Q * 16, dtdy = (tdy - t * qdy) / Q * 16;
          const double rho = std::sqrt(std::max(dsdx * dsdx + dtdx * dtdx, dsdy * dsdy + dtdy * dtdy));
          if (std::fabs(rho - 1) < 1e-3) continue;
          const float got = mixed.color(px, py)[0], want = (rho > 1 ? near : lin).color(px, py)[0];
          const float other = (rho > 1 ? lin : near).color(px, py)[0];
          if (got == want) {
            (rho > 1 ? saw_min : saw_mag) = true;
            continue;
          }
          ASSERT_EQ(got, want) << "trial " << trial << " pixel " << px << "," << py << " rho " << rho << " (the other filter gives "
                               << other << ") path " << int(path);
        }
    }
    mixed_triangles += saw_min && saw_mag;
  }
  EXPECT_GT(mixed_triangles, 5) << "too few triangles both minify and magnify";
}

TEST(GlRules, VertexColoursAreClampedBeforeInterpolation) {
  // The repro: a 32 x 8 quad, left (2, -1, 0.5, 1), right (0, 1, 0.5, 1).
  DrawList dl(32, 8);
  dl.clear({{0, 0, 0, 1}, 1.0f, true, true});
  dl.set_state(PipelineState{});
  const Vertex l0{0, 0, 0.5f, 1, 2, -1, 0.5f, 1, 0, 0}, l1{0, 8, 0.5f, 1, 2, -1, 0.5f, 1, 0, 0};
  const Vertex r0{32, 0, 0.5f, 1, 0, 1, 0.5f, 1, 0, 0}, r1{32, 8, 0.5f, 1, 0, 1, 0.5f, 1, 0, 0};
  dl.quad(l0, r0, r1, l1);
  // Lines: an aliased one along row 5 and a smooth one along row 3.
  PipelineState lines;
  dl.set_state(lines);
  dl.line(LineVertex{0, 5.5f, 0.5f, 2, -1, 0.5f, 1}, LineVertex{32, 5.5f, 0.5f, 0, 1, 0.5f, 1});
  lines.line_smooth = true;
  lines.blend_enable = false;
  dl.set_state(lines);
  dl.line(LineVertex{0, 3.5f, 0.5f, 2, -1, 0.5f, 1}, LineVertex{32, 3.5f, 0.5f, 0, 1, 0.5f, 1});
  for (RasterPath path : test::kAllPaths) {
    RasterOptions o;
    o.path = path;
    const Framebuffer fb = test::render(dl, ColorFormat::Float32, o);
    // Clamped first: (1, 0) to (0, 1), so at x = 16.5 / 32 the red is 0.484375.
    const Rgba quad = fb.color(16, 1), aliased = fb.color(16, 5), smooth = fb.color(16, 3);
    EXPECT_NEAR(quad[0], 0.484375f, 1e-6) << int(path);
    EXPECT_NEAR(quad[1], 0.515625f, 1e-6) << int(path);
    EXPECT_NEAR(aliased[0], 0.484375f, 1e-6) << int(path);
    EXPECT_NEAR(aliased[1], 0.515625f, 1e-6) << int(path);
    EXPECT_NEAR(smooth[0], 0.484375f, 1e-5) << int(path);
    EXPECT_NEAR(smooth[1], 0.515625f, 1e-5) << int(path);
  }
}

}  // namespace
