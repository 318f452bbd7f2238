#include "workloads.h"

#include "demo/demo_drawlist.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "splat/splat_common.h"

namespace refsplat::bench {

namespace {

struct Rng {  // SplitMix64
  uint64_t s;
  float next() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return float((z ^ (z >> 31)) >> 40) / float(1 << 24);
  }
};

}  // namespace

DrawList textured_quads_workload(int quads) {
  DrawList dl(512, 512);
  dl.clear({{0, 0, 0, 1}, 1.0f, true, true});
  PipelineState st = translucent_state();
  st.texture_enable = true;
  st.texture = dl.upload_texture(radial_bump_texture(32));
  st.env_mode = TexEnvMode::Blend;
  st.env_color = {1.0f, 0.8f, 0.3f, 1.0f};
  dl.set_state(st);
  Rng rng{1};
  std::vector<Vertex> v;
  v.reserve(size_t(quads) * 4);
  for (int i = 0; i < quads; ++i) {
    const float x = rng.next() * 480, y = rng.next() * 480, z = rng.next();
    const float r = rng.next(), g = rng.next(), b = rng.next(), a = 0.2f + 0.6f * rng.next();
    v.push_back({x, y, z, 1, r, g, b, a, 0, 0});
    v.push_back({x + 32, y, z, 1, r, g, b, a, 1, 0});
    v.push_back({x + 32, y + 32, z, 1, r, g, b, a, 1, 1});
    v.push_back({x, y + 32, z, 1, r, g, b, a, 0, 1});
  }
  dl.quads(v);
  return dl;
}

DrawList lines_workload(bool smooth, int lines) {
  DrawList dl(512, 512);
  dl.clear({{0, 0, 0, 1}, 1.0f, true, true});
  PipelineState st = translucent_state();
  st.line_smooth = smooth;
  st.line_width = 1.0f;
  dl.set_state(st);
  Rng rng{2};
  std::vector<LineVertex> v;
  v.reserve(size_t(lines) * 2);
  for (int i = 0; i < lines; ++i) {
    const float x = 16 + rng.next() * 480, y = 16 + rng.next() * 480, z = rng.next();
    const float len = 10 + 5 * rng.next(), ang = rng.next() * 6.2831853f;
    v.push_back({x, y, z, rng.next(), rng.next(), rng.next(), 0.0f});
    v.push_back({x + len * std::cos(ang), y + len * std::sin(ang), z, rng.next(), rng.next(), rng.next(), 0.9f});
  }
  dl.lines(v);
  return dl;
}

}  // namespace refsplat::bench
