// Line Bundles: each parameter changes the generated lines as the thesis
// says; bundles do not depend on the view; degenerate vectors; threads and
// golden hashes.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "io/image_hash.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"
#include "splat/techniques.h"
#include "test_util.h"
#include "volume/procedural.h"

using namespace refsplat;

namespace {

struct Fixture {
  Volume vol = tornado_volume(16);
  const Field& v = vol.field("velocity");
  Camera cam{{2.5, -1.5, 1.2}, {0.5, 0.5, 0.5}, {0, 0, 1}, Projection::Perspective, 64, 64};
  double vref = largest_magnitude(v);
  size_t point = vol.grid().index(9, 4, 7);
};

TEST(LineBundles, CountsLengthsAndOrientation) {
  Fixture f;
  LineBundleParams p;
  p.lines = 13;
  p.vec_scale = 1.5;
  p.splat_size = 2.0;
  const auto lines = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, f.cam);
  ASSERT_EQ(lines.size(), 13u);
  const glm::dvec3 vv(f.v.vector(f.point));
  const double unit = f.vol.grid().min_spacing();
  const double want = 2.0 * 1.5 * glm::length(vv) / f.vref * unit;
  for (const BundleLine& l : lines) {
    const glm::dvec3 d = l.head - l.tail;
    EXPECT_NEAR(glm::length(d), want, 1e-12);
    EXPECT_NEAR(glm::dot(glm::normalize(d), glm::normalize(vv)), 1.0, 1e-12);  // along the field
    EXPECT_NEAR(glm::length(l.middle - 0.5 * (l.head + l.tail)), 0.0, 1e-12);
  }
  // Twice the vector scale, twice the length.
  p.vec_scale = 3.0;
  const auto longer = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, f.cam);
  EXPECT_NEAR(glm::length(longer[0].head - longer[0].tail), 2 * want, 1e-12);
}

TEST(LineBundles, HeadTailAndColourJitter) {
  Fixture f;
  LineBundleParams p;
  p.lines = 200;
  p.opacity = 0.6f;
  p.hsv_jitter = {0.05f, 0.0f, 0.0f};
  p.base_color = {0.9f, 0.3f, 0.2f};
  const float base_hue = rgb_to_hsv(p.base_color).x;
  const auto lines = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, f.cam);
  float hue_lo = 1, hue_hi = -1;
  for (const BundleLine& l : lines) {
    EXPECT_EQ(l.tail_color.a, 0.0f);  // the tail fades out completely
    EXPECT_FLOAT_EQ(l.middle_color.a, 0.6f);
    EXPECT_FLOAT_EQ(l.head_color.a, 0.6f * p.head_alpha);  // the head only slightly
    const glm::vec3 mid = rgb_to_hsv(glm::vec3(l.middle_color)), head = rgb_to_hsv(glm::vec3(l.head_color));
    EXPECT_NEAR(head.y, mid.y * (1 - p.head_desaturation), 1e-5f);  // desaturated head
    float dh = mid.x - base_hue;
    dh -= std::round(dh);
    hue_lo = std::min(hue_lo, dh);
    hue_hi = std::max(hue_hi, dh);
  }
  EXPECT_GE(hue_lo, -0.05f - 1e-6f);
  EXPECT_LE(hue_hi, 0.05f + 1e-6f);
  EXPECT_GT(hue_hi - hue_lo, 0.08f);  // the jitter is used
  // Plain two-vertex lines: no fading.
  p.head_and_tail = false;
  const auto plain = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, f.cam);
  EXPECT_EQ(plain[0].tail_color.a, 0.6f);
}

TEST(LineBundles, PositionsAndJitterStayInBounds) {
  Fixture f;
  LineBundleParams p;
  p.lines = 500;
  p.splat_size = 1.0;
  p.vec_scale = 0;  // points, to test the placement alone
  p.vec_jitter = {0.2, 0.1, 0.3};
  const double unit = f.vol.grid().min_spacing();
  const auto& d = f.vol.grid().dims();
  for (size_t pt : {f.point, size_t(100), size_t(2000)}) {
    const glm::dvec3 c = f.vol.grid().position(int(pt % d[0]), int(pt / d[0] % d[1]), int(pt / (d[0] * d[1])));
    const auto lines = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(pt)), p, {}, f.vref, f.cam);
    glm::dvec3 mean(0);
    for (const BundleLine& l : lines) {
      mean += l.middle;
      // Inside the rotated unit cube around the jittered centre.
      EXPECT_LE(glm::length(l.middle - c), (0.5 * std::sqrt(3.0) + glm::length(p.vec_jitter)) * unit + 1e-12);
    }
    mean /= double(lines.size());
    const glm::dvec3 off = (mean - c) / unit;  // about the jitter (500 lines average the cube out)
    EXPECT_LE(std::fabs(off.x), 0.2 + 0.05);
    EXPECT_LE(std::fabs(off.y), 0.1 + 0.05);
    EXPECT_LE(std::fabs(off.z), 0.3 + 0.05);
  }
}

TEST(LineBundles, BundlesDoNotDependOnTheViewOrTheSeedDoes) {
  Fixture f;
  LineBundleParams p;
  const Camera other({-2, 3, 0.2}, {0.5, 0.5, 0.5}, {0, 0, 1}, Projection::Orthographic, 32, 32);
  const auto a = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, f.cam);
  const auto b = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, other);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].head, b[i].head);
    EXPECT_EQ(a[i].middle_color, b[i].middle_color);
  }
  p.seed = 2;
  const auto c = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, f.cam);
  EXPECT_NE(a[0].head, c[0].head);
  // Neighbouring points get different bundles.
  const auto n = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point + 1)), LineBundleParams{}, {}, f.vref, f.cam);
  EXPECT_NE(a[0].middle - f.vol.grid().position(9, 4, 7), n[0].middle - f.vol.grid().position(10, 4, 7));
}

TEST(LineBundles, LightingScalesTheBundlesColour) {
  Fixture f;
  LineBundleParams p;
  p.hsv_jitter = {0, 0, 0};
  p.base_color = {0.4f, 0.4f, 0.4f};
  const auto dark = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, f.cam);
  p.lighting = true;
  const auto lit = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(f.point)), p, {}, f.vref, f.cam);
  const float s = lit[0].middle_color.r / dark[0].middle_color.r;
  EXPECT_GE(s, p.ambient - 1e-6f);
  EXPECT_LE(s, p.ambient + p.diffuse + 1e-6f);
  for (const BundleLine& l : lit) EXPECT_FLOAT_EQ(l.middle_color.r / dark[0].middle_color.r, s);  // one scale per bundle
}

TEST(LineBundles, DegenerateVectorsAreSkippedWithoutNaN) {
  Volume vol(Grid::regular({4, 1, 1}));
  const Field& v = vol.add_vector("v", {0, 0, 0, NAN, 0, 0, 1e-30f, 0, 0, 1, 0, 0});
  Camera cam({1.5, 0, 5}, {1.5, 0, 0}, {0, 1, 0}, Projection::Orthographic, 32, 32);
  LineBundleParams p;
  EXPECT_TRUE(make_bundle(vol.grid(), v, SplatPoint::at(vol.grid(), uint32_t(0)), p, {}, 1.0, cam).empty());  // zero: no direction
  EXPECT_TRUE(make_bundle(vol.grid(), v, SplatPoint::at(vol.grid(), uint32_t(1)), p, {}, 1.0, cam).empty());  // missing
  const auto tiny = make_bundle(vol.grid(), v, SplatPoint::at(vol.grid(), uint32_t(2)), p, {}, 1.0, cam);      // tiny: drawn, about zero length
  ASSERT_EQ(tiny.size(), 25u);
  p.min_vec_length = 0.5;
  EXPECT_TRUE(make_bundle(vol.grid(), v, SplatPoint::at(vol.grid(), uint32_t(2)), p, {}, 1.0, cam).empty());
  EXPECT_EQ(make_bundle(vol.grid(), v, SplatPoint::at(vol.grid(), uint32_t(3)), p, {}, 1.0, cam).size(), 25u);
  p.max_vec_length = 0.9;
  EXPECT_TRUE(make_bundle(vol.grid(), v, SplatPoint::at(vol.grid(), uint32_t(3)), p, {}, 1.0, cam).empty());
  DrawList dl(32, 32);
  const std::vector<uint32_t> order{0, 1, 2, 3};
  EXPECT_EQ(emit_line_bundles(dl, SplatPoints(vol.grid(), order), v, cam, LineBundleParams{}, {}), 2u);
  EXPECT_EQ(dl.line_vertices().size(), 2u * 25u * 4u);
  for (const LineVertex& lv : dl.line_vertices())
    for (float x : {lv.x, lv.y, lv.z, lv.r, lv.g, lv.b, lv.a}) EXPECT_FALSE(std::isnan(x));
}

TEST(LineBundles, ATableOfPrebuiltBundlesIsSharedByEqualColours) {
  Fixture f;
  const Field& m = f.vol.field("magnitude");
  const TransferFunction tf(ColorMap::named("cold-to-hot"), 0, 0.32f);
  BundleColoring coloring{&m, &tf};
  LineBundleParams p;
  p.table_size = 4;
  p.vec_jitter = {0, 0, 0};
  // Two points whose magnitudes fall into the same quarter of the range.
  const auto& d = f.vol.grid().dims();
  size_t a = SIZE_MAX, b = SIZE_MAX;
  for (size_t q = 0; q < m.data.size() && b == SIZE_MAX; ++q) {
    if (int(m.data[q] / 0.32f * 4) != 1) continue;
    (a == SIZE_MAX ? a : b) = q;
  }
  ASSERT_NE(b, SIZE_MAX);
  const auto la = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(a)), p, coloring, f.vref, f.cam);
  const auto lb = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(b)), p, coloring, f.vref, f.cam);
  ASSERT_EQ(la.size(), lb.size());
  for (size_t i = 0; i < la.size(); ++i) EXPECT_EQ(la[i].middle_color, lb[i].middle_color);  // one prebuilt bundle
  // Without the table every splat has its own.
  p.table_size = 0;
  const auto ua = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(a)), p, coloring, f.vref, f.cam);
  const auto ub = make_bundle(f.vol.grid(), f.v, SplatPoint::at(f.vol.grid(), uint32_t(b)), p, coloring, f.vref, f.cam);
  EXPECT_NE(ua[0].middle_color, ub[0].middle_color);
  (void)d;
}

Scene bundle_scene(bool smooth, bool color) {
  Scene s = example_scene("tornado-line-bundles");
  s.size = 20;
  s.width = s.height = 128;
  s.line_bundles.smooth = smooth;
  s.color_by_scalar = color;
  s.threads = 1;
  return s;
}

TEST(LineBundles, ThreadCountIndependentAndGolden) {
  const std::pair<bool, bool> cases[] = {{true, true}, {false, false}};
  const char* golden[] = {"3bf5904d17d05b32", "ac4ef1fabcd6a440"};
  for (int c = 0; c < 2; ++c) {
    Scene s = bundle_scene(cases[c].first, cases[c].second);
    const Framebuffer a = SceneRenderer(s, load_scene_volume(s)).render(0, RasterOptions{});
    s.threads = 2;
    RasterOptions two;
    two.threads = 2;
    two.tile_size = 32;
    const Framebuffer b = SceneRenderer(s, load_scene_volume(s)).render(0, two);
    EXPECT_TRUE(test::same_pixels(a, b)) << test::first_difference(a, b);
    EXPECT_EQ(hex64(hash_framebuffer(a)), golden[c]);
  }
}

}  // namespace
