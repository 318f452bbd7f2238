// The fast tiers drop triangles whose fragments change nothing (alpha 0
// under "over" blending; raster/noop_fragments_p.h). The reference tier
// draws them: every tier must still give the reference's bytes, colour and
// depth, and the drop must really happen where it is allowed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "raster/renderer.h"
#include "test_util.h"

using namespace refsplat;

namespace {

// Random quads and triangles, a third of them with alpha exactly 0 (flat,
// constant or per vertex, affine or perspective), under random states: the
// splatting blends and the ones where alpha 0 is not a no-op (ONE as the
// source factor, depth writes, REPLACE of a texture with alpha).
DrawList zero_alpha_stream(uint64_t seed, int n) {
  test::Rng rng{seed};
  DrawList dl(120, 90);
  dl.clear({{0.2f, 0.1f, 0.0f, 0.3f}, 0.8f, true, true});
  std::vector<uint32_t> tex;
  const TexFormat formats[] = {TexFormat::Luminance, TexFormat::LuminanceAlpha, TexFormat::Rgba};
  for (int i = 0; i < 6; ++i) {
    const TexFormat f = formats[i % 3];
    const int w = 1 + rng.index(20), h = 1 + rng.index(20);
    std::vector<uint8_t> t(size_t(w) * h * channel_count(f));
    for (auto& v : t) v = rng.coin(0.3) ? 0 : uint8_t(rng.index(256));
    tex.push_back(dl.upload_texture(Texture::from_u8(f, w, h, std::move(t))));
  }
  const std::pair<BlendFactor, BlendFactor> blends[] = {{BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha},
                                                        {BlendFactor::Zero, BlendFactor::OneMinusSrcAlpha},
                                                        {BlendFactor::One, BlendFactor::OneMinusSrcAlpha},
                                                        {BlendFactor::SrcAlpha, BlendFactor::One},
                                                        {BlendFactor::DstColor, BlendFactor::Zero}};
  const TexEnvMode envs[] = {TexEnvMode::Modulate, TexEnvMode::Blend, TexEnvMode::Replace, TexEnvMode::Decal};
  for (int i = 0; i < n; ++i) {
    if (i % 5 == 0) {
      PipelineState st;
      st.blend_enable = rng.coin(0.9);
      std::tie(st.blend_src, st.blend_dst) = blends[rng.coin(0.6) ? 0 : rng.index(5)];
      st.depth_test = rng.coin(0.7);
      st.depth_func = CompareFunc::Less;
      st.depth_write = rng.coin(0.25);
      st.alpha_test = rng.coin(0.1);
      st.alpha_func = CompareFunc::GreaterEqual;
      st.texture_enable = rng.coin(0.8);
      st.texture = tex[rng.index(6)];
      st.env_mode = envs[rng.coin(0.6) ? 0 : rng.index(4)];
      st.env_color = {rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
      st.wrap_s = st.wrap_t = TexWrap::ClampToEdge;
      st.shade_model = rng.coin(0.2) ? ShadeModel::Flat : ShadeModel::Smooth;
      dl.set_state(st);
    }
    const float cx = rng.range(-10, 130), cy = rng.range(-10, 100), h = rng.range(0.5f, 20);
    const bool zero = rng.coin(0.35), perspective = rng.coin(0.3), per_vertex = rng.coin(0.5);
    Vertex v[4];
    const float xs[4] = {cx - h, cx + h, cx + h, cx - h}, ys[4] = {cy - h, cy - h, cy + h, cy + h};
    const float ss[4] = {0, 1, 1, 0}, ts[4] = {0, 0, 1, 1};
    const float a = rng.range(0, 1);
    for (int k = 0; k < 4; ++k) {
      v[k] = {xs[k], ys[k], rng.range(0, 1), 1, rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), a, ss[k], ts[k]};
      if (zero) v[k].a = 0.0f;
      if (!zero && per_vertex) v[k].a = rng.range(0, 1);
      if (perspective) v[k].q = rng.range(0.3f, 3);
    }
    if (rng.coin(0.7))
      dl.quads(v);
    else
      dl.triangles(std::span<const Vertex>(v, 3));
  }
  return dl;
}

// Renders dl into a fresh framebuffer of format f, optionally filled first.
Framebuffer render(const DrawList& dl, ColorFormat f, RasterPath path, RasterStats* stats,
                   float fill_red = 0.0f) {
  Framebuffer fb(dl.width(), dl.height(), f);
  if (f == ColorFormat::Float32) std::fill_n(fb.plane_f32(0), fb.pixel_count(), fill_red);
  RasterOptions o;
  o.path = path;
  o.threads = 2;
  o.tile_size = 32;
  const RasterStats s = rasterize(dl, fb, o);
  if (stats != nullptr) *stats = s;
  return fb;
}

uint32_t bits(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

TEST(NoopTriangles, EveryTierGivesTheReferencesBytesAndDropsSome) {
  for (uint64_t seed : {11, 12, 13}) {
    const DrawList dl = zero_alpha_stream(seed, 3000);
    for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8}) {
      RasterStats ref_stats;
      const Framebuffer ref = render(dl, f, RasterPath::Reference, &ref_stats);
      for (RasterPath p : {RasterPath::Scalar, RasterPath::Simd, RasterPath::Wide}) {
        RasterStats s;
        const Framebuffer fast = render(dl, f, p, &s);
        EXPECT_TRUE(test::same_pixels(ref, fast))
            << "seed " << seed << " " << to_string(f) << " " << to_string(p) << ": " << test::first_difference(ref, fast);
        // The drop happened, and is not counted as culling.
        EXPECT_EQ(ref_stats.dropped, 0u);
        EXPECT_GT(s.dropped, ref_stats.primitives / 20) << to_string(p);
        EXPECT_EQ(s.culled, ref_stats.culled) << to_string(p);
        EXPECT_LT(s.fragments, ref_stats.fragments) << to_string(p);
      }
    }
  }
}

TEST(NoopTriangles, TheOptionKeepsThem) {
  const DrawList dl = zero_alpha_stream(21, 500);
  RasterStats ref_stats;
  render(dl, ColorFormat::Float32, RasterPath::Reference, &ref_stats);
  Framebuffer fb(dl.width(), dl.height());
  RasterOptions o;
  o.path = RasterPath::Wide;
  o.drop_noop_triangles = false;
  const RasterStats s = rasterize(dl, fb, o);
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(s.fragments, ref_stats.fragments);
}

// One zero-alpha splat quad over the whole image, "over" blending.
DrawList zero_alpha_quad(DrawList dl) {
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = BlendFactor::SrcAlpha;
  st.blend_dst = BlendFactor::OneMinusSrcAlpha;
  dl.set_state(st);
  const float w = float(dl.width()), h = float(dl.height());
  const Vertex v[4] = {{0, 0, 0.5f, 1, 1, 1, 1, 0, 0, 0},
                       {w, 0, 0.5f, 1, 1, 1, 1, 0, 1, 0},
                       {w, h, 0.5f, 1, 1, 1, 1, 0, 1, 1},
                       {0, h, 0.5f, 1, 1, 1, 1, 0, 0, 1}};
  dl.quads(v);
  return dl;
}

// -0 + +0 is +0: a zero-alpha fragment over a -0 changes the pixel's bits,
// so a float framebuffer holding -0 keeps every triangle.
TEST(NoopTriangles, AFloatBufferHoldingNegativeZeroKeepsThem) {
  const DrawList dl = zero_alpha_quad(DrawList(40, 30));
  for (RasterPath p : {RasterPath::Reference, RasterPath::Wide}) {
    RasterStats s;
    const Framebuffer fb = render(dl, ColorFormat::Float32, p, &s, -0.0f);
    EXPECT_EQ(bits(fb.plane_f32(0)[5 * 40 + 7]), bits(0.0f)) << to_string(p) << ": the fragment was not drawn";
    EXPECT_EQ(s.dropped, 0u) << to_string(p);
  }
  // And a clean one drops it.
  RasterStats s;
  render(dl, ColorFormat::Float32, RasterPath::Wide, &s, 0.25f);
  EXPECT_EQ(s.dropped, 2u);
  EXPECT_EQ(s.culled, 0u);
}

// A DrawList that can itself write a -0 (a float texture's -0 texel,
// modulated and written without blending) keeps every triangle too.
TEST(NoopTriangles, ADrawListThatCanWriteNegativeZeroKeepsThem) {
  DrawList dl(40, 30);
  dl.clear({{0.5f, 0.5f, 0.5f, 0.5f}, 1.0f, true, true});
  const uint32_t t = dl.upload_texture(Texture::from_f32(TexFormat::Luminance, 1, 1, {-0.0f}));
  PipelineState st;
  st.texture_enable = true;
  st.texture = t;
  st.env_mode = TexEnvMode::Modulate;
  dl.set_state(st);
  const Vertex v[4] = {{0, 0, 0.5f, 1, 1, 1, 1, 1, 0, 0},
                       {40, 0, 0.5f, 1, 1, 1, 1, 1, 1, 0},
                       {40, 30, 0.5f, 1, 1, 1, 1, 1, 1, 1},
                       {0, 30, 0.5f, 1, 1, 1, 1, 1, 0, 1}};
  dl.quads(v);  // red = 1 * -0 = -0 everywhere
  const DrawList both = zero_alpha_quad(dl);
  for (RasterPath p : {RasterPath::Reference, RasterPath::Wide}) {
    const Framebuffer fb = render(both, ColorFormat::Float32, p, nullptr);
    EXPECT_EQ(bits(fb.plane_f32(0)[5 * 40 + 7]), bits(0.0f)) << to_string(p) << ": the zero-alpha quad was dropped";
  }
  const Framebuffer first = render(dl, ColorFormat::Float32, RasterPath::Wide, nullptr);
  EXPECT_EQ(bits(first.plane_f32(0)[5 * 40 + 7]), bits(-0.0f)) << "the first quad should write -0";
}

// The framebuffer's own record of holding no -0 or NaN, which spares
// rasterize() its scan: set by construction and clearing, kept by a call
// that cannot write one, ended by a caller's plane access or by a call that
// can write one; the next call then finds the -0 it wrote.
TEST(NoopTriangles, TheFramebufferKnowsWhenItHoldsNoNegativeZero) {
  Framebuffer fb(40, 30);
  EXPECT_TRUE(fb.known_sign_clean());
  fb.plane_f32(0)[0] = -0.0f;
  EXPECT_FALSE(fb.known_sign_clean());
  fb.clear_color({0.1f, 0.2f, 0.3f, 0.4f});
  EXPECT_TRUE(fb.known_sign_clean());
  RasterOptions o;
  o.path = RasterPath::Wide;
  rasterize(zero_alpha_quad(DrawList(40, 30)), fb, o);
  EXPECT_TRUE(fb.known_sign_clean()) << "a sign-safe DrawList keeps it";
  const Framebuffer copy = fb;
  EXPECT_TRUE(copy.known_sign_clean());

  // A DrawList that writes -0 (a float texture's -0 texel, no blending).
  DrawList writes(40, 30);
  const uint32_t t = writes.upload_texture(Texture::from_f32(TexFormat::Luminance, 1, 1, {-0.0f}));
  PipelineState st;
  st.texture_enable = true;
  st.texture = t;
  writes.set_state(st);
  const Vertex v[4] = {{0, 0, 0.5f, 1, 1, 1, 1, 1, 0, 0},
                       {40, 0, 0.5f, 1, 1, 1, 1, 1, 1, 0},
                       {40, 30, 0.5f, 1, 1, 1, 1, 1, 1, 1},
                       {0, 30, 0.5f, 1, 1, 1, 1, 1, 0, 1}};
  writes.quads(v);
  rasterize(writes, fb, o);
  EXPECT_FALSE(fb.known_sign_clean());
  EXPECT_EQ(bits(static_cast<const Framebuffer&>(fb).plane_f32(0)[5 * 40 + 7]), bits(-0.0f));
  RasterStats s = rasterize(zero_alpha_quad(DrawList(40, 30)), fb, o);
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(bits(static_cast<const Framebuffer&>(fb).plane_f32(0)[5 * 40 + 7]), bits(0.0f))
      << "the zero-alpha quad over the -0 must be drawn, as the reference draws it";
}
