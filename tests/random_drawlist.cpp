// The seeded random DrawList of test_util.h, on its own: raster only, so
// that the architecture check (tests/arch) can draw it without GoogleTest.
#include <cmath>
#include <vector>

#include "test_util.h"

namespace refsplat::test {

namespace {

Texture random_texture(Rng& rng) {
  const TexFormat formats[] = {TexFormat::Luminance, TexFormat::LuminanceAlpha, TexFormat::Rgba};
  const TexFormat f = formats[rng.index(3)];
  const int w = 1 << rng.index(6), h = 1 << rng.index(6);
  const size_t n = size_t(w) * h * channel_count(f);
  if (rng.coin()) {
    std::vector<uint8_t> t(n);
    for (auto& v : t) v = uint8_t(rng.index(256));
    return Texture::from_u8(f, w, h, std::move(t));
  }
  std::vector<float> t(n);
  for (auto& v : t) v = float(rng.uniform());
  return Texture::from_f32(f, w, h, std::move(t));
}

PipelineState random_state(Rng& rng, uint32_t textures) {
  PipelineState s;
  s.blend_enable = rng.coin(0.8);
  s.blend_src = BlendFactor(rng.index(kBlendFactorCount));
  s.blend_dst = BlendFactor(rng.index(kBlendFactorCount - 1));  // SRC_ALPHA_SATURATE is source-only
  if (rng.coin(0.5)) {
    s.blend_src = BlendFactor::SrcAlpha;
    s.blend_dst = BlendFactor::OneMinusSrcAlpha;
  }
  s.depth_test = rng.coin(0.6);
  s.depth_func = CompareFunc(rng.index(kCompareFuncCount));
  s.depth_write = rng.coin(0.5);
  s.alpha_test = rng.coin(0.2);
  s.alpha_func = CompareFunc(rng.index(kCompareFuncCount));
  s.alpha_ref = float(rng.uniform());
  s.texture_enable = textures > 0 && rng.coin(0.7);
  s.texture = textures > 0 ? uint32_t(rng.index(int(textures))) : kNoTexture;
  s.env_mode = TexEnvMode(rng.index(4));
  s.env_color = {float(rng.uniform()), float(rng.uniform()), float(rng.uniform()), float(rng.uniform())};
  s.min_filter = TexFilter(rng.index(2));
  s.mag_filter = TexFilter(rng.index(2));
  s.wrap_s = TexWrap(rng.index(3));
  s.wrap_t = TexWrap(rng.index(3));
  s.border_color = {float(rng.uniform()), float(rng.uniform()), float(rng.uniform()), float(rng.uniform())};
  s.line_width = rng.coin() ? 1.0f : rng.range(0.5f, 4.0f);
  s.line_smooth = rng.coin(0.6);
  s.point_size = float(1 + rng.index(4));
  s.shade_model = rng.coin(0.8) ? ShadeModel::Smooth : ShadeModel::Flat;
  return s;
}

Vertex random_vertex(Rng& rng, float cx, float cy, float spread, bool perspective) {
  Vertex v;
  v.x = cx + rng.range(-spread, spread);
  v.y = cy + rng.range(-spread, spread);
  v.z = rng.range(0, 1);
  v.q = perspective ? rng.range(0.25f, 4.0f) : 1.0f;
  v.r = rng.range(0, 1);
  v.g = rng.range(0, 1);
  v.b = rng.range(0, 1);
  v.a = rng.range(0, 1);
  v.s = rng.range(-1.5f, 2.5f);
  v.t = rng.range(-1.5f, 2.5f);
  return v;
}

}  // namespace

DrawList random_drawlist(uint64_t seed, int width, int height, int primitives) {
  Rng rng{seed};
  DrawList dl(width, height);
  dl.clear({{0.1f, 0.2f, 0.3f, 0.5f}, 1.0f, true, true});
  uint32_t textures = 0;
  for (int i = 0; i < 3; ++i) {
    dl.upload_texture(random_texture(rng));
    ++textures;
  }
  for (int i = 0; i < primitives; ++i) {
    if (rng.coin(0.1)) dl.set_state(random_state(rng, textures));
    if (rng.coin(0.002)) dl.clear({{float(rng.uniform()), 0, 0, 1}, float(rng.uniform()), rng.coin(), rng.coin()});
    const float cx = rng.range(-20.0f, float(width) + 20), cy = rng.range(-20.0f, float(height) + 20);
    const float spread = rng.coin(0.9) ? rng.range(1, 24) : rng.range(24, float(width));
    switch (rng.index(5)) {
      case 0: {
        const bool persp = rng.coin(0.3);
        Vertex v[3];
        for (auto& x : v) x = random_vertex(rng, cx, cy, spread, persp);
        dl.triangles(v);
        break;
      }
      case 1: {
        // A screen-aligned textured square, the splat shape.
        const float h = spread * 0.5f;
        Vertex v[4];
        for (int k = 0; k < 4; ++k) v[k] = random_vertex(rng, cx, cy, 0, false);
        const float z = v[0].z;
        const float xs[4] = {cx - h, cx + h, cx + h, cx - h}, ys[4] = {cy - h, cy - h, cy + h, cy + h};
        const float ss[4] = {0, 1, 1, 0}, ts[4] = {0, 0, 1, 1};
        for (int k = 0; k < 4; ++k) {
          v[k].x = xs[k];
          v[k].y = ys[k];
          v[k].z = z;
          v[k].s = ss[k];
          v[k].t = ts[k];
          if (rng.coin(0.7)) {
            v[k].r = v[0].r, v[k].g = v[0].g, v[k].b = v[0].b, v[k].a = v[0].a;
          }
        }
        dl.quads(v);
        break;
      }
      case 2:
      case 3: {
        LineVertex a{cx, cy, rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
        LineVertex b = a;
        const int kind = rng.index(6);
        const float len = kind == 0 ? rng.range(0, 0.3f) : rng.range(0, spread);
        const float ang = kind == 1 ? 0.0f : kind == 2 ? 0.7853982f : rng.range(0, 6.2831853f);
        b.x = a.x + len * std::cos(ang);
        b.y = a.y + len * std::sin(ang);
        b.z = rng.range(0, 1);
        b.a = rng.range(0, 1);
        dl.line(a, b);
        break;
      }
      default: {
        LineVertex p{cx, cy, rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
        dl.points(std::span<const LineVertex>(&p, 1));
        break;
      }
    }
  }
  return dl;
}

}  // namespace refsplat::test
