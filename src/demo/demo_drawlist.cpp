#include "demo/demo_drawlist.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "splat/splat_common.h"
#include "util/pinned_math.h"

namespace refsplat {

namespace {

// A small deterministic generator (xorshift), so the demo is the same everywhere.
struct Rng {
  uint64_t s;
  float next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return float((s >> 40) & 0xffffff) / float(1 << 24);
  }
};

}  // namespace

Texture radial_bump_texture(int n) {
  std::vector<uint8_t> texels(size_t(n) * n * 2);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n * 2 - 1, y = (j + 0.5) / n * 2 - 1;
      const double r2 = x * x + y * y;
      const double v = r2 < 1 ? (1 - r2) * (1 - r2) : 0;
      texels[(size_t(j) * n + i) * 2 + 0] = uint8_t(std::lround(255 * std::sqrt(v)));
      texels[(size_t(j) * n + i) * 2 + 1] = uint8_t(std::lround(255 * v));
    }
  return Texture::from_u8(TexFormat::LuminanceAlpha, n, n, std::move(texels));
}

DrawList make_demo_drawlist(int width, int height) {
  DrawList dl(width, height);
  const float W = float(width), H = float(height);
  dl.clear({{0.05f, 0.06f, 0.09f, 1.0f}, 1.0f, true, true});

  // Opaque floor: a smooth-shaded quad in the lower third, depth written.
  PipelineState opaque;
  opaque.depth_test = true;
  opaque.depth_func = CompareFunc::Less;
  opaque.depth_write = true;
  dl.set_state(opaque);
  dl.quad({0, 0, 0.5f, 1, 0.15f, 0.16f, 0.2f, 1, 0, 0}, {W, 0, 0.5f, 1, 0.25f, 0.2f, 0.15f, 1, 0, 0},
          {W, H * 0.3f, 0.5f, 1, 0.3f, 0.3f, 0.35f, 1, 0, 0}, {0, H * 0.3f, 0.5f, 1, 0.2f, 0.25f, 0.3f, 1, 0, 0});

  // Translucent splats behind (z = 0.7) and in front of (z = 0.3) the floor:
  // depth test on, depth write off, BLEND env with a per-splat env colour.
  const uint32_t tex = dl.upload_texture(radial_bump_texture(32));
  PipelineState splat = translucent_state();
  splat.texture_enable = true;
  splat.texture = tex;
  splat.env_mode = TexEnvMode::Blend;
  Rng rng{0x9e3779b97f4a7c15ull};
  const float size = std::fmax(8.0f, W / 16);
  for (int i = 0; i < 600; ++i) {
    const float cx = rng.next() * W, cy = rng.next() * H;
    const float z = (i % 2) ? 0.3f : 0.7f;
    const float hue = cx / W;
    splat.env_color = {1.0f, 0.4f + 0.6f * hue, 0.2f + 0.8f * (1 - hue), 1};
    dl.set_state(splat);
    const float r = 0.2f, g = 0.3f, b = 0.9f * cy / H, a = 0.7f;
    const float h = 0.5f * size * (0.6f + 0.8f * rng.next());
    dl.quad({cx - h, cy - h, z, 1, r, g, b, a, 0, 0}, {cx + h, cy - h, z, 1, r, g, b, a, 1, 0},
            {cx + h, cy + h, z, 1, r, g, b, a, 1, 1}, {cx - h, cy + h, z, 1, r, g, b, a, 0, 1});
  }

  // A spiral of smooth lines, colour interpolated along each segment, the
  // tail transparent as in a line bundle.
  PipelineState lines;
  lines.blend_enable = true;
  lines.blend_src = BlendFactor::SrcAlpha;
  lines.blend_dst = BlendFactor::OneMinusSrcAlpha;
  lines.line_smooth = true;
  lines.line_width = 1.5f;
  dl.set_state(lines);
  const float cx = W * 0.5f, cy = H * 0.55f;
  for (int i = 0; i < 400; ++i) {
    const float t0 = i * 0.05f, t1 = t0 + 0.05f;
    const float r0 = 4 + t0 * W / 50, r1 = 4 + t1 * W / 50;
    const float c = float(i) / 400;
    dl.line({cx + r0 * pm::cos(t0), cy + r0 * pm::sin(t0), 0, 1, c, 1 - c, 0.25f},
            {cx + r1 * pm::cos(t1), cy + r1 * pm::sin(t1), 0, 1, 1, 1 - c, 1});
  }

  // Aliased lines (width 1 and 3) and points along the bottom edge.
  PipelineState aliased;
  aliased.line_width = 1;
  dl.set_state(aliased);
  for (int i = 0; i < 16; ++i) {
    const float x = W * (i + 0.5f) / 16;
    dl.line({x, H * 0.02f, 0, 0.9f, 0.9f, 0.9f, 1}, {x + W / 40, H * 0.12f, 0, 0.9f, 0.5f, 0.1f, 1});
  }
  aliased.line_width = 3;
  dl.set_state(aliased);
  dl.line({W * 0.05f, H * 0.2f, 0, 0.2f, 0.8f, 1, 1}, {W * 0.95f, H * 0.25f, 0, 1, 0.2f, 0.8f, 1});
  PipelineState points;
  points.point_size = 3;
  dl.set_state(points);
  std::vector<LineVertex> pts;
  for (int i = 0; i < 32; ++i) pts.push_back({W * (i + 0.5f) / 32, H * 0.15f, 0, 1, 1, 0.3f, 1});
  dl.points(pts);
  return dl;
}

}  // namespace refsplat
