// Blend factors, depth functions with the write mask on and off, alpha test
// and the 8-bit framebuffer conversion, end to end through rendered quads.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

using namespace refsplat;

namespace {

// Alpha 0.5 against reference 0.5.
bool detail_expect_pass(CompareFunc f) {
  switch (f) {
    case CompareFunc::Equal:
    case CompareFunc::LessEqual:
    case CompareFunc::GreaterEqual:
    case CompareFunc::Always:
      return true;
    default:
      return false;
  }
}

Vertex V(float x, float y, float z, const float c[4]) { return Vertex{x, y, z, 1, c[0], c[1], c[2], c[3], 0, 0}; }

void full_quad(DrawList& dl, float z, const float c[4]) {
  const float w = float(dl.width()), h = float(dl.height());
  dl.quad(V(0, 0, z, c), V(w, 0, z, c), V(w, h, z, c), V(0, h, z, c));
}

// Destination (0.2, 0.4, 0.6, 0.5), source (0.9, 0.5, 0.1, 0.25).
constexpr float kDst[4] = {0.2f, 0.4f, 0.6f, 0.5f};
constexpr float kSrc[4] = {0.9f, 0.5f, 0.1f, 0.25f};

struct FactorCase {
  BlendFactor f;
  float expect[4];  // the factor's value per channel for kSrc over kDst
};
const FactorCase kFactors[] = {
    {BlendFactor::Zero, {0, 0, 0, 0}},
    {BlendFactor::One, {1, 1, 1, 1}},
    {BlendFactor::SrcColor, {0.9f, 0.5f, 0.1f, 0.25f}},
    {BlendFactor::OneMinusSrcColor, {0.1f, 0.5f, 0.9f, 0.75f}},
    {BlendFactor::DstColor, {0.2f, 0.4f, 0.6f, 0.5f}},
    {BlendFactor::OneMinusDstColor, {0.8f, 0.6f, 0.4f, 0.5f}},
    {BlendFactor::SrcAlpha, {0.25f, 0.25f, 0.25f, 0.25f}},
    {BlendFactor::OneMinusSrcAlpha, {0.75f, 0.75f, 0.75f, 0.75f}},
    {BlendFactor::DstAlpha, {0.5f, 0.5f, 0.5f, 0.5f}},
    {BlendFactor::OneMinusDstAlpha, {0.5f, 0.5f, 0.5f, 0.5f}},
    {BlendFactor::SrcAlphaSaturate, {0.25f, 0.25f, 0.25f, 1.0f}},  // min(As, 1 - Ad) = 0.25
};

Rgba blend_once(BlendFactor src, BlendFactor dst) {
  DrawList dl(2, 2);
  full_quad(dl, 0.5f, kDst);
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = src;
  st.blend_dst = dst;
  dl.set_state(st);
  full_quad(dl, 0.5f, kSrc);
  return test::render(dl).color(0, 0);
}

TEST(Blend, EverySourceFactor) {
  for (const FactorCase& c : kFactors) {
    const Rgba got = blend_once(c.f, BlendFactor::Zero);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], kSrc[k] * c.expect[k], 1e-6f) << to_string(c.f) << " " << k;
  }
}

TEST(Blend, EveryDestinationFactor) {
  for (const FactorCase& c : kFactors) {
    if (c.f == BlendFactor::SrcAlphaSaturate) continue;  // source only in GL 1.x
    const Rgba got = blend_once(BlendFactor::Zero, c.f);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], kDst[k] * c.expect[k], 1e-6f) << to_string(c.f) << " " << k;
  }
}

TEST(Blend, OverAndAdditive) {
  Rgba over = blend_once(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
  EXPECT_NEAR(over[0], 0.9f * 0.25f + 0.2f * 0.75f, 1e-6f);
  Rgba premul = blend_once(BlendFactor::One, BlendFactor::OneMinusSrcAlpha);
  EXPECT_NEAR(premul[2], 0.1f + 0.6f * 0.75f, 1e-6f);
  // The float framebuffer does not clamp: emission accumulates past 1.
  Rgba add = blend_once(BlendFactor::One, BlendFactor::One);
  EXPECT_NEAR(add[0], 1.1f, 1e-6f);
}

TEST(Blend, SaturateAsDestinationIsRejected) {
  DrawList dl(2, 2);
  PipelineState st;
  st.blend_dst = BlendFactor::SrcAlphaSaturate;
  EXPECT_THROW(dl.set_state(st), std::invalid_argument);
}

// An opaque quad at depth 0.5 with depth writes, then a translucent quad at
// depth zt with the given func and write mask.
struct DepthResult {
  Rgba color;
  float depth;
};
DepthResult depth_case(CompareFunc func, bool write, float zt) {
  DrawList dl(2, 2);
  PipelineState opaque;
  opaque.depth_test = true;
  opaque.depth_func = CompareFunc::Always;
  dl.set_state(opaque);
  const float red[4] = {1, 0, 0, 1};
  full_quad(dl, 0.5f, red);
  PipelineState splat;
  splat.depth_test = true;
  splat.depth_func = func;
  splat.depth_write = write;
  splat.blend_enable = true;
  splat.blend_src = BlendFactor::SrcAlpha;
  splat.blend_dst = BlendFactor::OneMinusSrcAlpha;
  dl.set_state(splat);
  const float blue[4] = {0, 0, 1, 0.5f};
  full_quad(dl, zt, blue);
  const Framebuffer fb = test::render(dl);
  return {fb.color(1, 1), fb.depth(1, 1)};
}

TEST(Depth, EveryFuncWithWriteMaskOnAndOff) {
  struct Case {
    CompareFunc f;
    bool pass_in_front, pass_equal, pass_behind;
  };
  const Case cases[] = {
      {CompareFunc::Never, false, false, false},       {CompareFunc::Less, true, false, false},
      {CompareFunc::Equal, false, true, false},        {CompareFunc::LessEqual, true, true, false},
      {CompareFunc::Greater, false, false, true},      {CompareFunc::NotEqual, true, false, true},
      {CompareFunc::GreaterEqual, false, true, true},  {CompareFunc::Always, true, true, true},
  };
  for (const Case& c : cases) {
    for (bool write : {false, true}) {
      const std::pair<float, bool> probes[] = {{0.25f, c.pass_in_front}, {0.5f, c.pass_equal}, {0.75f, c.pass_behind}};
      for (auto [z, pass] : probes) {
        const DepthResult r = depth_case(c.f, write, z);
        SCOPED_TRACE(std::string(to_string(c.f)) + (write ? " write" : " nowrite") + " z=" + std::to_string(z));
        if (pass) {
          EXPECT_NEAR(r.color[0], 0.5f, 1e-6f);  // blended: red * 0.5 + blue * 0.5
          EXPECT_NEAR(r.color[2], 0.5f, 1e-6f);
          EXPECT_EQ(r.depth, write ? z : 0.5f);
        } else {
          EXPECT_EQ(r.color[0], 1.0f);
          EXPECT_EQ(r.color[2], 0.0f);
          EXPECT_EQ(r.depth, 0.5f);
        }
      }
    }
  }
}

TEST(Depth, TestButDoNotSet) {
  // The splat rule of thesis 5.2: behind the opaque quad it is hidden; in
  // front it blends and leaves the depth buffer as the opaque quad set it.
  const DepthResult behind = depth_case(CompareFunc::Less, false, 0.75f);
  EXPECT_EQ(behind.color[0], 1.0f);
  const DepthResult front = depth_case(CompareFunc::Less, false, 0.25f);
  EXPECT_NEAR(front.color[2], 0.5f, 1e-6f);
  EXPECT_EQ(front.depth, 0.5f);
}

TEST(AlphaTest, EveryFunc) {
  for (int f = 0; f < kCompareFuncCount; ++f) {
    DrawList dl(2, 2);
    PipelineState st;
    st.alpha_test = true;
    st.alpha_func = CompareFunc(f);
    st.alpha_ref = 0.5f;
    dl.set_state(st);
    const float c[4] = {1, 1, 1, 0.5f};
    full_quad(dl, 0.5f, c);
    const bool pass = detail_expect_pass(CompareFunc(f));
    EXPECT_EQ(test::render(dl).color(0, 0)[0], pass ? 1.0f : 0.0f) << to_string(CompareFunc(f));
  }
}

TEST(Unorm8, ConversionAndBlendRounding) {
  EXPECT_EQ(float_to_unorm8(0.0f), 0);
  EXPECT_EQ(float_to_unorm8(1.0f), 255);
  EXPECT_EQ(float_to_unorm8(2.0f), 255);
  EXPECT_EQ(float_to_unorm8(-1.0f), 0);
  EXPECT_EQ(float_to_unorm8(std::nanf("")), 0);
  EXPECT_EQ(float_to_unorm8(0.5f), 128);  // 127.5 rounds up
  EXPECT_EQ(float_to_unorm8(127.4f / 255), 127);
  for (int i = 0; i < 256; ++i) EXPECT_EQ(float_to_unorm8(kUnorm8ToFloat[i]), i);
  // Over in 8 bits: dst 51/255, src 0.9 at alpha 0.25 -> round(255 * (0.225 + 0.15)).
  DrawList dl(2, 2);
  const float d[4] = {0.2f, 0.2f, 0.2f, 1};
  full_quad(dl, 0.5f, d);
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = BlendFactor::SrcAlpha;
  st.blend_dst = BlendFactor::OneMinusSrcAlpha;
  dl.set_state(st);
  const float s[4] = {0.9f, 0.9f, 0.9f, 0.25f};
  full_quad(dl, 0.5f, s);
  const Framebuffer fb = test::render(dl, ColorFormat::Unorm8);
  EXPECT_EQ(fb.plane_u8(0)[0], 96);  // 0.9 * 0.25 + (51/255) * 0.75 = 0.375 -> 95.625 -> 96
  // Emission saturates at 255 in 8 bits.
  DrawList add(2, 2);
  PipelineState ad;
  ad.blend_enable = true;
  ad.blend_src = ad.blend_dst = BlendFactor::One;
  add.set_state(ad);
  full_quad(add, 0.5f, s);
  full_quad(add, 0.5f, s);
  EXPECT_EQ(test::render(add, ColorFormat::Unorm8).plane_u8(0)[0], 255);
}

}  // namespace
