#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "io/image_io.h"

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

Framebuffer render(const DrawList& dl, ColorFormat format, const RasterOptions& opt) {
  Framebuffer fb(dl.width(), dl.height(), format);
  rasterize(dl, fb, opt);
  return fb;
}

bool same_pixels(const Framebuffer& a, const Framebuffer& b) {
  return a.width() == b.width() && a.height() == b.height() && a.format() == b.format() &&
         std::memcmp(a.color_bytes(), b.color_bytes(), a.color_byte_count()) == 0 &&
         std::memcmp(a.depth_data(), b.depth_data(), size_t(a.width()) * a.height() * 4) == 0;
}

std::string first_difference(const Framebuffer& a, const Framebuffer& b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Rgba ca = a.color(x, y), cb = b.color(x, y);
      if (std::memcmp(ca.data(), cb.data(), 16) != 0 || a.depth(x, y) != b.depth(x, y))
        return std::to_string(x) + "," + std::to_string(y) + ": (" + std::to_string(ca[0]) + " " +
               std::to_string(ca[1]) + " " + std::to_string(ca[2]) + " " + std::to_string(ca[3]) + ") vs (" +
               std::to_string(cb[0]) + " " + std::to_string(cb[1]) + " " + std::to_string(cb[2]) + " " +
               std::to_string(cb[3]) + ")";
    }
  return "";
}

namespace {

uint64_t units_of(const Command& c) {
  switch (c.op) {
    case Op::Triangles:
      return c.count / 3;
    case Op::Quads:
      return c.count / 4;
    case Op::Lines:
      return c.count / 2;
    case Op::Points:
      return c.count;
    default:
      return 0;
  }
}

uint32_t vertices_per_unit(Op op) { return op == Op::Triangles ? 3 : op == Op::Quads ? 4 : op == Op::Lines ? 2 : 1; }

uint64_t primitive_units(const DrawList& dl) {
  uint64_t n = 0;
  for (const Command& c : dl.commands()) n += units_of(c);
  return n;
}

std::string output_dir() {
  const char* d = std::getenv("REFSPLAT_TEST_OUTPUT");
  return d != nullptr && d[0] != '\0' ? std::string(d) : ::testing::TempDir();
}

Framebuffer difference_image(const Framebuffer& a, const Framebuffer& b) {
  Framebuffer d(a.width(), a.height());
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Rgba ca = a.color(x, y), cb = b.color(x, y);
      const bool differ = std::memcmp(ca.data(), cb.data(), 16) != 0 || a.depth(x, y) != b.depth(x, y);
      const size_t p = size_t(y) * size_t(a.width()) + size_t(x);
      const float grey = 0.3f * (ca[0] + ca[1] + ca[2]) / 3.0f;
      d.plane_f32(0)[p] = differ ? 1.0f : grey;
      d.plane_f32(1)[p] = differ ? 0.0f : grey;
      d.plane_f32(2)[p] = differ ? 0.0f : grey;
      d.plane_f32(3)[p] = 1.0f;
    }
  return d;
}

}  // namespace

DrawList drawlist_prefix(const DrawList& dl, uint64_t primitives) {
  DrawList out(dl.width(), dl.height());
  for (size_t i = 1; i < dl.states().size(); ++i) out.add_state_entry(dl.states()[i]);
  for (const ClearValues& c : dl.clears()) out.add_clear_entry(c);
  for (const auto& t : dl.textures()) out.add_texture_entry(t);
  out.mutable_vertices() = dl.vertices();
  out.mutable_line_vertices() = dl.line_vertices();
  uint64_t left = primitives;
  for (const Command& c : dl.commands()) {
    const uint64_t units = units_of(c);
    if (units == 0) {
      out.append_command(c);
      continue;
    }
    if (left == 0) break;
    const uint64_t take = std::min(units, left);
    out.append_command({c.op, c.index, uint32_t(take) * vertices_per_unit(c.op)});
    left -= take;
  }
  return out;
}

std::string compare_renders(const DrawList& dl, ColorFormat format, const RasterOptions& a, const RasterOptions& b,
                            const std::string& name) {
  return compare_renderers(
      dl, [&](const DrawList& d) { return render(d, format, a); }, [&](const DrawList& d) { return render(d, format, b); },
      name);
}

std::string compare_renderers(const DrawList& dl, const Renderer& ra, const Renderer& rb, const std::string& name) {
  if (same_pixels(ra(dl), rb(dl))) return "";
  // The shortest differing prefix: its last primitive is the first one
  // drawn differently (or the first whose difference stays visible).
  uint64_t good = 0, bad = primitive_units(dl);
  while (bad - good > 1) {
    const uint64_t mid = good + (bad - good) / 2;
    const DrawList p = drawlist_prefix(dl, mid);
    (same_pixels(ra(p), rb(p)) ? good : bad) = mid;
  }
  const DrawList p = drawlist_prefix(dl, bad);
  const Framebuffer fa = ra(p), fb = rb(p);
  // Locate primitive number bad - 1 (0-based) in the command stream.
  uint64_t seen = 0;
  size_t command = 0;
  uint64_t within = 0;
  for (size_t i = 0; i < dl.commands().size(); ++i) {
    const uint64_t u = units_of(dl.commands()[i]);
    if (seen + u >= bad) {
      command = i, within = bad - seen - 1;
      break;
    }
    seen += u;
  }
  const std::string base = output_dir() + "/" + name;
  write_image(fa, base + "-a.png", true);
  write_image(fb, base + "-b.png", true);
  write_image(difference_image(fa, fb), base + "-diff.png");
  const Command& c = dl.commands()[command];
  return "first difference at primitive " + std::to_string(bad - 1) + " (command " + std::to_string(command) + ", " +
         to_string(c.op) + " #" + std::to_string(within) + "), pixel " + first_difference(fa, fb) + "; images " + base +
         "-{a,b,diff}.png";
}

std::string compare_tiers(const DrawList& dl, ColorFormat format, const std::string& name, RasterOptions base) {
  RasterOptions ref = base;
  ref.path = RasterPath::Reference;
  std::string out;
  for (RasterPath p : {RasterPath::Scalar, RasterPath::Simd}) {
    RasterOptions o = base;
    o.path = p;
    const std::string r = compare_renders(dl, format, ref, o, name + "-" + to_string(p));
    if (!r.empty()) out += std::string(to_string(p)) + " vs reference: " + r + "\n";
  }
  return out;
}

}  // namespace refsplat::test
