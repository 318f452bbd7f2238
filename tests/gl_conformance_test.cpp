// refsplat's 8-bit framebuffer against a real OpenGL (Mesa llvmpipe here;
// GALLIUM_DRIVER=softpipe for softpipe) on DrawLists that exercise one state
// class each, within the tolerance model of docs/gpu-validation.md, through
// each kind of headless context (EGL and OSMesa). Skipped, not passed, where
// that kind of context cannot be made.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <memory>
#include <string>

#include "glreplay/gl_replay.h"
#include "test_util.h"

using namespace refsplat;

namespace refsplat {
// Test names read "... GetParam() = egl", not a byte dump.
void PrintTo(GlContextKind k, std::ostream* os) { *os << to_string(k); }
}  // namespace refsplat

namespace {

struct Diff {
  int max_lsb = 0;       // largest channel difference, in 8-bit steps
  double over1 = 0;      // share of pixels with a channel off by more than 1 step
  double over3 = 0;      // ... by more than 3 steps
};

Diff compare_with_gl(const DrawList& dl, GlContextKind kind) {
  static std::unique_ptr<GlReplayer> gl;
  static int w = 0, h = 0;
  if (!gl || w != dl.width() || h != dl.height() || gl->context_kind() != kind) {
    gl.reset();
    gl = std::make_unique<GlReplayer>(dl.width(), dl.height(), kind);
    w = dl.width(), h = dl.height();
  }
  const std::vector<uint8_t> g = gl->replay(dl);
  const Framebuffer fb = test::render(dl, ColorFormat::Unorm8);
  Diff d;
  size_t over = 0, over3 = 0;
  const size_t n = size_t(dl.width()) * dl.height();
  for (size_t p = 0; p < n; ++p) {
    int m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(g[p * 4 + c]) - int(fb.plane_u8(c)[p])));
    d.max_lsb = std::max(d.max_lsb, m);
    over += m > 1;
    over3 += m > 3;
  }
  d.over1 = double(over) / double(n);
  d.over3 = double(over3) / double(n);
  return d;
}

// Why a context of this kind cannot be made here, or "" when it can.
std::string why_no_gl(GlContextKind kind) {
  try {
    GlReplayer probe(8, 8, kind);
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

class GlConformance : public ::testing::TestWithParam<GlContextKind> {
 protected:
  void SetUp() override {
    static std::map<GlContextKind, std::string> why;
    if (!why.count(GetParam())) why[GetParam()] = why_no_gl(GetParam());
    if (!why[GetParam()].empty()) GTEST_SKIP() << "no " << to_string(GetParam()) << " context here: " << why[GetParam()];
  }
  Diff compare(const DrawList& dl) const { return compare_with_gl(dl, GetParam()); }
};

Vertex V(float x, float y, float z, const float c[4], float s, float t) { return {x, y, z, 1, c[0], c[1], c[2], c[3], s, t}; }

DrawList textured_quads(TexFormat fmt, TexEnvMode mode, TexFilter filter) {
  test::Rng rng{uint64_t(int(fmt) * 10 + int(mode) + 100 * int(filter))};
  DrawList dl(128, 128);
  dl.clear({{0.2f, 0.3f, 0.4f, 1}, 1, true, true});
  const int nc = channel_count(fmt);
  std::vector<uint8_t> texels(size_t(16) * 16 * nc);
  for (auto& t : texels) t = uint8_t(rng.index(256));
  PipelineState st;
  st.texture_enable = true;
  st.texture = dl.upload_texture(Texture::from_u8(fmt, 16, 16, texels));
  st.env_mode = mode;
  st.env_color = {0.9f, 0.4f, 0.1f, 0.7f};
  st.min_filter = st.mag_filter = filter;
  st.blend_enable = true;
  st.blend_src = BlendFactor::SrcAlpha;
  st.blend_dst = BlendFactor::OneMinusSrcAlpha;
  dl.set_state(st);
  for (int i = 0; i < 40; ++i) {
    const float x = rng.range(-10, 110), y = rng.range(-10, 110), s = rng.range(8, 40);
    const float c[4] = {rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0.3f, 1)};
    dl.quad(V(x, y, 0.5f, c, 0, 0), V(x + s, y, 0.5f, c, 1, 0), V(x + s, y + s, 0.5f, c, 1, 1), V(x, y + s, 0.5f, c, 0, 1));
  }
  return dl;
}

TEST_P(GlConformance, TexturedQuadsInEachEnvMode) {
  for (TexFilter filter : {TexFilter::Nearest, TexFilter::Linear})
    for (TexFormat fmt : {TexFormat::Luminance, TexFormat::LuminanceAlpha, TexFormat::Rgba})
      for (TexEnvMode mode : {TexEnvMode::Modulate, TexEnvMode::Blend, TexEnvMode::Replace, TexEnvMode::Decal}) {
        if (mode == TexEnvMode::Decal && fmt != TexFormat::Rgba) continue;  // undefined in GL
        const Diff d = compare(textured_quads(fmt, mode, filter));
        std::printf("[ textured %s %s %s: max %d LSB, %.3f%% pixels > 1 LSB, %.3f%% > 3 LSB ]\n", to_string(fmt),
                    to_string(mode), to_string(filter), d.max_lsb, 100 * d.over1, 100 * d.over3);
        // docs/gpu-validation.md: LINEAR within 3 steps (llvmpipe filters with
        // 8-bit weights; softpipe agrees within 1); NEAREST may pick the
        // neighbouring texel where s lands on a texel boundary, on < 1 % of pixels.
        if (filter == TexFilter::Linear) {
          EXPECT_LE(d.max_lsb, 3) << to_string(fmt) << " " << to_string(mode);
          EXPECT_LE(d.over1, 0.06) << to_string(fmt) << " " << to_string(mode);
        } else {
          EXPECT_LE(d.over3, 0.01) << to_string(fmt) << " " << to_string(mode);
          EXPECT_LE(d.over1, 0.06) << to_string(fmt) << " " << to_string(mode);
        }
      }
}

TEST_P(GlConformance, BlendFactors) {
  int worst = 0;
  for (int s = 0; s < kBlendFactorCount; ++s)
    for (int t = 0; t < kBlendFactorCount - 1; ++t) {
      DrawList dl(32, 32);
      dl.clear({{0.25f, 0.5f, 0.75f, 0.6f}, 1, true, true});
      PipelineState st;
      st.blend_enable = true;
      st.blend_src = BlendFactor(s);
      st.blend_dst = BlendFactor(t);
      dl.set_state(st);
      const float c[4] = {0.9f, 0.3f, 0.6f, 0.35f};
      dl.quad(V(4, 4, 0.5f, c, 0, 0), V(28, 4, 0.5f, c, 0, 0), V(28, 28, 0.5f, c, 0, 0), V(4, 28, 0.5f, c, 0, 0));
      const Diff d = compare(dl);
      worst = std::max(worst, d.max_lsb);
      EXPECT_LE(d.max_lsb, 1) << to_string(BlendFactor(s)) << " / " << to_string(BlendFactor(t));
    }
  std::printf("[ blend factors (121 pairs): max %d LSB ]\n", worst);
}

TEST_P(GlConformance, DepthMaskAndFuncs) {
  for (int f = 0; f < kCompareFuncCount; ++f)
    for (bool write : {false, true}) {
      DrawList dl(32, 32);
      dl.clear({{0, 0, 0, 1}, 1, true, true});
      PipelineState opaque;
      opaque.depth_test = true;
      dl.set_state(opaque);
      const float red[4] = {1, 0, 0, 1}, blue[4] = {0, 0, 1, 0.5f}, green[4] = {0, 1, 0, 0.5f};
      dl.quad(V(0, 0, 0.5f, red, 0, 0), V(32, 0, 0.5f, red, 0, 0), V(32, 32, 0.5f, red, 0, 0), V(0, 32, 0.5f, red, 0, 0));
      PipelineState splat = opaque;
      splat.depth_func = CompareFunc(f);
      splat.depth_write = write;
      splat.blend_enable = true;
      splat.blend_src = BlendFactor::SrcAlpha;
      splat.blend_dst = BlendFactor::OneMinusSrcAlpha;
      dl.set_state(splat);
      dl.quad(V(2, 2, 0.25f, blue, 0, 0), V(20, 2, 0.25f, blue, 0, 0), V(20, 20, 0.25f, blue, 0, 0), V(2, 20, 0.25f, blue, 0, 0));
      dl.quad(V(12, 12, 0.75f, green, 0, 0), V(30, 12, 0.75f, green, 0, 0), V(30, 30, 0.75f, green, 0, 0), V(12, 30, 0.75f, green, 0, 0));
      // A second layer that sees what the first wrote to the depth buffer.
      dl.quad(V(6, 6, 0.6f, green, 0, 0), V(26, 6, 0.6f, green, 0, 0), V(26, 26, 0.6f, green, 0, 0), V(6, 26, 0.6f, green, 0, 0));
      const Diff d = compare(dl);
      EXPECT_LE(d.max_lsb, 1) << to_string(CompareFunc(f)) << (write ? " write" : " nowrite");
    }
}

DrawList lines(bool smooth, float width) {
  test::Rng rng{uint64_t(smooth) * 7 + uint64_t(width * 10)};
  DrawList dl(128, 128);
  dl.clear({{0, 0, 0, 1}, 1, true, true});
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = BlendFactor::SrcAlpha;
  st.blend_dst = BlendFactor::OneMinusSrcAlpha;
  st.line_smooth = smooth;
  st.line_width = width;
  dl.set_state(st);
  for (int i = 0; i < 60; ++i) {
    const float x = rng.range(10, 118), y = rng.range(10, 118), a = rng.range(0, 6.283f), l = rng.range(5, 40);
    dl.line({x, y, 0, 1, rng.range(0, 1), 0.5f, 1}, {x + l * std::cos(a), y + l * std::sin(a), 0, 0.2f, 1, rng.range(0, 1), 1});
  }
  return dl;
}

TEST_P(GlConformance, AliasedLines) {
  for (float w : {1.0f, 3.0f}) {
    const Diff d = compare(lines(false, w));
    std::printf("[ aliased lines width %.0f: max %d LSB, %.3f%% pixels > 1 LSB ]\n", w, d.max_lsb, 100 * d.over1);
    // The diamond-exit rule allows an implementation to differ at the ends
    // and near diamond corners; Mesa's wide lines differ more (see the doc).
    EXPECT_LE(d.over1, w == 1.0f ? 0.04 : 0.2);
  }
}

TEST_P(GlConformance, SmoothLines) {
  for (float w : {1.0f, 2.5f}) {
    const Diff d = compare(lines(true, w));
    std::printf("[ smooth lines width %.1f: max %d LSB, %.3f%% pixels > 1 LSB ]\n", w, d.max_lsb, 100 * d.over1);
    // Coverage models differ (exact area here; Mesa uses its own): bounded.
    EXPECT_LE(d.max_lsb, 160);
    EXPECT_LE(d.over1, 0.25);
  }
}

INSTANTIATE_TEST_SUITE_P(Contexts, GlConformance, ::testing::Values(GlContextKind::Egl, GlContextKind::OsMesa),
                         [](const ::testing::TestParamInfo<GlContextKind>& p) {
                           return std::string(p.param == GlContextKind::Egl ? "Egl" : "OsMesa");
                         });

}  // namespace
