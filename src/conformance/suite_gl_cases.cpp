// The core set: one case per GL rule refsplat implements (docs/raster.md),
// each a small fixed DrawList. The pseudo-random placements come from a
// fixed 64-bit generator seeded per case, so every machine draws the same.
#include <cctype>
#include <cmath>
#include <string>

#include "conformance/suite_cases.h"
#include "raster/texture.h"
#include "util/pinned_math.h"
#include "util/splitmix64.h"

namespace refsplat::conformance {
namespace {

// 24-bit floats from the fixed generator: every machine draws the same.
struct CaseRng : SplitMix64 {
  float unit() { return float(next_u64() >> 40) * (1.0f / 16777216.0f); }  // [0, 1)
  float range(float lo, float hi) { return lo + (hi - lo) * unit(); }
};

Vertex V(float x, float y, float z, const Rgba& c, float s = 0, float t = 0) {
  return {x, y, z, 1, c[0], c[1], c[2], c[3], s, t};
}

void square(DrawList& dl, float x, float y, float size, float z, const Rgba& c) {
  dl.quad(V(x, y, z, c), V(x + size, y, z, c), V(x + size, y + size, z, c), V(x, y + size, z, c));
}

// "LUMINANCE_ALPHA" -> "luminance-alpha", "SRC_ALPHA" -> "src-alpha".
std::string slug(const char* gl_name) {
  std::string s(gl_name);
  for (char& ch : s) ch = ch == '_' ? '-' : char(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

PipelineState over_blend() {
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = BlendFactor::SrcAlpha;
  st.blend_dst = BlendFactor::OneMinusSrcAlpha;
  return st;
}

Texture random_texture(CaseRng& rng, TexFormat fmt, int size) {
  std::vector<uint8_t> texels(size_t(size) * size * size_t(channel_count(fmt)));
  for (auto& t : texels) t = uint8_t(rng.next_u64() >> 56);
  return Texture::from_u8(fmt, size, size, std::move(texels));
}

// 40 textured, coloured, blended squares of random size and place, the
// wrap modes taking turns and every other square's texture coordinates
// running from -0.5 to 1.5, so that every format x filter x environment
// case also covers every wrap mode.
DrawList textured_quads(TexFormat fmt, TexEnvMode mode, TexFilter filter, uint64_t seed) {
  CaseRng rng{seed};
  DrawList dl(128, 128);
  dl.clear({{0.2f, 0.3f, 0.4f, 1}, 1, true, true});
  PipelineState st = over_blend();
  st.texture_enable = true;
  st.texture = dl.upload_texture(random_texture(rng, fmt, 16));
  st.env_mode = mode;
  st.env_color = {0.9f, 0.4f, 0.1f, 0.7f};
  st.min_filter = st.mag_filter = filter;
  st.border_color = {1.0f, 0.5f, 0.0f, 0.8f};
  for (int i = 0; i < 40; ++i) {
    st.wrap_s = st.wrap_t = TexWrap(i % 3);
    dl.set_state(st);
    const float x = rng.range(-10, 110), y = rng.range(-10, 110), s = rng.range(8, 40);
    const float lo = i % 2 ? -0.5f : 0.0f, hi = i % 2 ? 1.5f : 1.0f;
    const Rgba c{rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0.3f, 1)};
    dl.quad(V(x, y, 0.5f, c, lo, lo), V(x + s, y, 0.5f, c, hi, lo), V(x + s, y + s, 0.5f, c, hi, hi),
            V(x, y + s, 0.5f, c, lo, hi));
  }
  return dl;
}

// Texture coordinates from -1 to 2 over each square: the wrap mode decides
// what lies outside [0, 1] (and CLAMP with LINEAR reaches the border colour).
DrawList wrapped_quads(TexWrap wrap, TexFilter filter) {
  CaseRng rng{1000 + uint64_t(wrap) * 10 + uint64_t(filter)};
  DrawList dl(96, 96);
  dl.clear({{0, 0, 0, 1}, 1, true, true});
  PipelineState st;
  st.texture_enable = true;
  st.texture = dl.upload_texture(random_texture(rng, TexFormat::Rgba, 8));
  st.env_mode = TexEnvMode::Replace;
  st.min_filter = st.mag_filter = filter;
  st.wrap_s = st.wrap_t = wrap;
  st.border_color = {1.0f, 0.5f, 0.0f, 1.0f};
  dl.set_state(st);
  const Rgba white{1, 1, 1, 1};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const float x = 4.0f + 46.0f * float(i), y = 4.0f + 46.0f * float(j), s = 42.0f - 10.0f * float(i + j);
      const float lo = -1.0f + 0.25f * float(i), hi = 2.0f - 0.25f * float(j);
      dl.quad(V(x, y, 0.5f, white, lo, lo), V(x + s, y, 0.5f, white, hi, lo), V(x + s, y + s, 0.5f, white, hi, hi),
              V(x, y + s, 0.5f, white, lo, hi));
    }
  return dl;
}

// One source factor against every destination factor GL 1.5 allows (all
// but SRC_ALPHA_SATURATE), a 16-pixel tile each, over a background whose
// alpha is not 1 so that the DST_ALPHA factors show.
DrawList blend_tiles(BlendFactor src) {
  DrawList dl(64, 48);
  dl.clear({{0.25f, 0.5f, 0.75f, 0.6f}, 1, true, true});
  const Rgba c{0.9f, 0.3f, 0.6f, 0.35f};
  for (int d = 0; d < kBlendFactorCount - 1; ++d) {
    PipelineState st;
    st.blend_enable = true;
    st.blend_src = src;
    st.blend_dst = BlendFactor(d);
    dl.set_state(st);
    square(dl, float(16 * (d % 4)) + 2, float(16 * (d / 4)) + 2, 12, 0.5f, c);
  }
  return dl;
}

// An opaque red square writes depth 0.5; blended squares at 0.25, 0.75 and
// 0.6 test against it with `func`, without writing depth in the left half
// and writing it in the right half (where the third square sees the first two).
DrawList depth_halves(CompareFunc func) {
  DrawList dl(64, 32);
  dl.clear({{0, 0, 0, 1}, 1, true, true});
  PipelineState opaque;
  opaque.depth_test = true;
  dl.set_state(opaque);
  square(dl, 0, 0, 32, 0.5f, {1, 0, 0, 1});
  square(dl, 32, 0, 32, 0.5f, {1, 0, 0, 1});
  for (bool write : {false, true}) {
    PipelineState st = over_blend();
    st.depth_test = true;
    st.depth_func = func;
    st.depth_write = write;
    dl.set_state(st);
    const float x = write ? 32.0f : 0.0f;
    square(dl, x + 2, 2, 18, 0.25f, {0, 0, 1, 0.5f});
    square(dl, x + 12, 12, 18, 0.75f, {0, 1, 0, 0.5f});
    square(dl, x + 6, 6, 20, 0.6f, {0, 1, 0, 0.5f});
  }
  return dl;
}

// Every alpha function against a reference of 0.5, each on a tile whose
// upper 12 rows ramp alpha from 0 to 1 across it and whose lower 4 rows
// hold exactly 0.5 (where EQUAL passes and LESS, GREATER do not).
DrawList alpha_test_tiles() {
  DrawList dl(64, 32);
  dl.clear({{0, 0, 0, 1}, 1, true, true});
  for (int f = 0; f < kCompareFuncCount; ++f) {
    PipelineState st;
    st.alpha_test = true;
    st.alpha_func = CompareFunc(f);
    st.alpha_ref = 0.5f;
    dl.set_state(st);
    const float x = float(16 * (f % 4)), y = float(16 * (f / 4));
    const Rgba a0{0.2f, 0.9f, 0.4f, 0.0f}, a1{0.9f, 0.2f, 0.4f, 1.0f}, half{0.9f, 0.9f, 0.2f, 0.5f};
    dl.quad(V(x, y + 4, 0.5f, a0), V(x + 16, y + 4, 0.5f, a1), V(x + 16, y + 16, 0.5f, a1), V(x, y + 16, 0.5f, a0));
    square(dl, x, y, 4, 0.5f, half);
    square(dl, x + 4, y, 4, 0.5f, half);
    square(dl, x + 8, y, 4, 0.5f, half);
    square(dl, x + 12, y, 4, 0.5f, half);
  }
  return dl;
}

// 60 random lines of one width, blended, their colours varying along them.
DrawList random_lines(bool smooth, float width, uint64_t seed) {
  CaseRng rng{seed};
  DrawList dl(128, 128);
  dl.clear({{0, 0, 0, 1}, 1, true, true});
  PipelineState st = over_blend();
  st.line_smooth = smooth;
  st.line_width = width;
  dl.set_state(st);
  for (int i = 0; i < 60; ++i) {
    // Each draw in its own statement: the order in which a call's
    // arguments are evaluated is unspecified (GCC and clang differ).
    const float x = rng.range(10, 118), y = rng.range(10, 118), a = rng.range(0, 6.283f), l = rng.range(5, 40);
    const float g0 = rng.range(0, 1), b1 = rng.range(0, 1);
    dl.line({x, y, 0, 1, g0, 0.5f, 1}, {x + l * pm::cos(a), y + l * pm::sin(a), 0, 0.2f, 1, b1, 1});
  }
  return dl;
}

DrawList random_points(float size, uint64_t seed) {
  CaseRng rng{seed};
  DrawList dl(64, 64);
  dl.clear({{0, 0, 0, 1}, 1, true, true});
  PipelineState st = over_blend();
  st.point_size = size;
  dl.set_state(st);
  std::vector<LineVertex> pts;
  for (int i = 0; i < 80; ++i)
    pts.push_back({rng.range(2, 62), rng.range(2, 62), 0, rng.range(0, 1), rng.range(0, 1), 1, rng.range(0.4f, 1)});
  dl.points(pts);
  return dl;
}

// Colours on the 8-bit rounding boundaries: tile k has the value
// (k + 0.5 + e) / 255 for e in {-1/64, +1/64}, so an implementation that
// truncates, or rounds half the wrong way by more than e, is off by one.
DrawList unorm8_rounding() {
  DrawList dl(64, 64);
  dl.clear({{0, 0, 0, 1}, 1, true, true});
  dl.set_state(PipelineState{});
  for (int k = 0; k < 256; ++k) {
    const float e = (k % 2 == 0 ? -1.0f : 1.0f) / 64.0f;
    const float v = (float(k) + 0.5f + e) / 255.0f, w = (float(255 - k) + 0.5f - e) / 255.0f;
    square(dl, float(4 * (k % 16)), float(4 * (k / 16)), 4, 0.5f, {v, w, v, 1});
  }
  return dl;
}

// Triangles with a different colour at each vertex, smooth and flat
// (the provoking vertex is the last of each triangle).
DrawList shaded_triangles(ShadeModel model) {
  CaseRng rng{2000 + uint64_t(model)};
  DrawList dl(64, 64);
  dl.clear({{0, 0, 0, 1}, 1, true, true});
  PipelineState st;
  st.shade_model = model;
  dl.set_state(st);
  std::vector<Vertex> v;
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k) {
      const float x = rng.range(-4, 68), y = rng.range(-4, 68);
      const Rgba c{rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), 1};  // a braced list is evaluated in order
      v.push_back(V(x, y, 0.5f, c));
    }
  dl.triangles(v);
  return dl;
}

std::string width_slug(float w) {
  std::string s = std::to_string(w);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  for (char& ch : s) ch = ch == '.' ? 'p' : ch;
  return s;
}

}  // namespace

std::vector<SuiteCase> gl_rule_cases() {
  std::vector<SuiteCase> cases;
  auto add = [&](std::string id, std::string feature, std::string tolerance, std::function<DrawList()> f) {
    cases.push_back({std::move(id), "core", std::move(feature), std::move(tolerance), "", 0, std::move(f)});
  };
  for (TexFilter filter : {TexFilter::Nearest, TexFilter::Linear})
    for (TexFormat fmt : {TexFormat::Luminance, TexFormat::LuminanceAlpha, TexFormat::Rgba})
      for (TexEnvMode mode : {TexEnvMode::Modulate, TexEnvMode::Blend, TexEnvMode::Replace, TexEnvMode::Decal}) {
        if (mode == TexEnvMode::Decal && fmt != TexFormat::Rgba) continue;  // undefined in GL 1.5 (table 3.22)
        const uint64_t seed = uint64_t(fmt) * 10 + uint64_t(mode) + 100 * uint64_t(filter);
        add("texture-" + slug(to_string(fmt)) + "-" + slug(to_string(mode)) + "-" + slug(to_string(filter)),
            std::string("a ") + to_string(fmt) + " texture, " + to_string(filter) + " filter, " + to_string(mode) +
                " environment, each wrap mode (GL 1.5 3.8.7, 3.8.8, 3.8.13), on blended coloured squares",
            filter == TexFilter::Linear ? "texture-linear" : "texture-nearest",
            [=] { return textured_quads(fmt, mode, filter, seed); });
      }
  for (TexWrap wrap : {TexWrap::Repeat, TexWrap::Clamp, TexWrap::ClampToEdge})
    for (TexFilter filter : {TexFilter::Nearest, TexFilter::Linear})
      add("texture-wrap-" + slug(to_string(wrap)) + "-" + slug(to_string(filter)),
          std::string("texture coordinates from -1 to 2 with wrap ") + to_string(wrap) + ", " + to_string(filter) +
              " filter, border colour (GL 1.5 3.8.7)",
          filter == TexFilter::Linear ? "texture-linear" : "texture-nearest", [=] { return wrapped_quads(wrap, filter); });
  for (int s = 0; s < kBlendFactorCount; ++s)
    add("blend-src-" + slug(to_string(BlendFactor(s))),
        std::string("source factor ") + to_string(BlendFactor(s)) +
            " with each destination factor, over a background of alpha 0.6 (GL 1.5 4.1.8)",
        "blend", [=] { return blend_tiles(BlendFactor(s)); });
  for (int f = 0; f < kCompareFuncCount; ++f)
    add("depth-" + slug(to_string(CompareFunc(f))),
        std::string("depth test ") + to_string(CompareFunc(f)) +
            " against an opaque square, without depth writes (left) and with them (right) (GL 1.5 4.1.5)",
        "depth", [=] { return depth_halves(CompareFunc(f)); });
  add("alpha-test", "every alpha test function against 0.5 on alpha ramps (GL 1.5 4.1.4)", "alpha-test", alpha_test_tiles);
  for (float w : {1.0f, 2.0f, 3.0f})
    add("lines-aliased-width-" + width_slug(w),
        "60 aliased lines of width " + width_slug(w) + ", blended, colours interpolated (GL 1.5 3.4.1, 3.4.2)",
        w == 1.0f ? "lines-aliased-width-1" : "lines-aliased-wide",
        [=] { return random_lines(false, w, 10 + uint64_t(w * 10)); });
  for (float w : {1.0f, 2.5f, 4.0f})
    add("lines-smooth-width-" + width_slug(w),
        "60 anti-aliased lines of width " + width_slug(w) + ", coverage as alpha, blended (GL 1.5 3.4.2)",
        "lines-smooth", [=] { return random_lines(true, w, 20 + uint64_t(w * 10)); });
  for (float size : {1.0f, 3.0f, 6.0f})
    add("points-size-" + width_slug(size), "80 aliased points of size " + width_slug(size) + ", blended (GL 1.5 3.3)",
        "points", [=] { return random_points(size, 30 + uint64_t(size)); });
  add("unorm8-rounding", "colours just either side of the 8-bit rounding boundaries (GL 1.5 2.14.9)", "exact-rounding",
      unorm8_rounding);
  add("shade-smooth", "triangles with a colour per vertex, smooth shading (GL 1.5 2.14.7)", "triangles",
      [] { return shaded_triangles(ShadeModel::Smooth); });
  add("shade-flat", "triangles with a colour per vertex, flat shading from the provoking vertex (GL 1.5 2.14.7)",
      "triangles", [] { return shaded_triangles(ShadeModel::Flat); });
  return cases;
}

}  // namespace refsplat::conformance
