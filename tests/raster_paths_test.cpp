// Fast paths against the reference path, on random streams restricted to
// the states the fast paths specialise, so that they really are exercised.
#include <gtest/gtest.h>

#include <cmath>

#include "raster/fast_paths_p.h"
#include "raster/setup_functions_p.h"
#include "raster/tile_raster_p.h"
#include "test_util.h"

using namespace refsplat;

namespace {

DrawList fast_path_stream(uint64_t seed, int n) {
  test::Rng rng{seed};
  DrawList dl(150, 110);
  dl.clear({{0.2f, 0.1f, 0.0f, 0.3f}, 0.8f, true, true});
  std::vector<uint32_t> tex;
  const TexFormat formats[] = {TexFormat::Luminance, TexFormat::LuminanceAlpha, TexFormat::Rgba};
  for (int i = 0; i < 6; ++i) {
    const TexFormat f = formats[i % 3];
    const int w = 1 + rng.index(33), h = 1 + rng.index(33);  // not only powers of two
    std::vector<uint8_t> t(size_t(w) * h * channel_count(f));
    for (auto& v : t) v = uint8_t(rng.index(256));
    tex.push_back(dl.upload_texture(Texture::from_u8(f, w, h, std::move(t))));
  }
  const std::pair<BlendFactor, BlendFactor> blends[] = {{BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha},
                                                        {BlendFactor::One, BlendFactor::OneMinusSrcAlpha},
                                                        {BlendFactor::One, BlendFactor::One},
                                                        {BlendFactor::Zero, BlendFactor::OneMinusSrcAlpha}};
  for (int i = 0; i < n; ++i) {
    if (i % 7 == 0) {
      PipelineState st;
      st.blend_enable = rng.coin(0.85);
      std::tie(st.blend_src, st.blend_dst) = blends[rng.index(4)];
      st.depth_test = rng.coin(0.7);
      st.depth_func = CompareFunc::Less;
      st.depth_write = rng.coin(0.3);
      st.texture_enable = rng.coin(0.9);
      st.texture = tex[rng.index(6)];
      st.env_mode = rng.coin() ? TexEnvMode::Blend : TexEnvMode::Modulate;
      st.env_color = {rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
      st.min_filter = rng.coin(0.8) ? TexFilter::Linear : TexFilter::Nearest;
      st.mag_filter = rng.coin(0.8) ? TexFilter::Linear : TexFilter::Nearest;
      st.wrap_s = TexWrap(rng.index(3));
      st.wrap_t = TexWrap(rng.index(3));
      st.border_color = {rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
      dl.set_state(st);
    }
    const float cx = rng.range(-10, 160), cy = rng.range(-10, 120), h = rng.range(0.3f, 30);
    const float z = rng.range(0, 1), a = rng.range(0, 1);
    const float s0 = rng.range(-2, 2), s1 = s0 + rng.range(-3, 3), t0 = rng.range(-2, 2), t1 = t0 + rng.range(-3, 3);
    if (rng.coin(0.3)) {
      // Lines under the same states: smooth and aliased, several widths.
      PipelineState st = dl.state();
      st.line_smooth = rng.coin(0.7);
      st.line_width = rng.coin() ? 1.0f : rng.range(0.5f, 3.5f);
      dl.set_state(st);
      const float len = rng.coin(0.1) ? rng.range(0, 0.2f) : rng.range(0.2f, 20), ang = rng.range(0, 6.2831853f);
      dl.line({cx, cy, z, rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), a},
              {cx + len * std::cos(ang), cy + len * std::sin(ang), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1),
               rng.range(0, 1), rng.range(0, 1)});
      continue;
    }
    const int kind = rng.index(4);
    Vertex v[4];
    const float xs[4] = {cx - h, cx + h, cx + h, cx - h}, ys[4] = {cy - h, cy - h, cy + h, cy + h};
    const float ss[4] = {s0, s1, s1, s0}, ts[4] = {t0, t0, t1, t1};
    for (int k = 0; k < 4; ++k) {
      v[k] = {xs[k], ys[k], z, 1, 0.9f, 0.5f, 0.2f, a, ss[k], ts[k]};
      if (kind == 1) {  // rotated: the general per-pixel path
        const float dx = xs[k] - cx, dy = ys[k] - cy;
        v[k].x = cx + 0.8f * dx - 0.6f * dy;
        v[k].y = cy + 0.6f * dx + 0.8f * dy;
      }
      if (kind == 2) {  // perspective and per-vertex colour
        v[k].q = rng.range(0.3f, 3);
        v[k].r = rng.range(0, 1);
        v[k].a = rng.range(0, 1);
      }
      if (kind == 3) v[k].z = rng.range(0, 1);
    }
    dl.quads(v);
  }
  return dl;
}

// A splatting state: textured (env BLEND, LINEAR), "over" blending, depth
// test LESS.
PipelineState splat_state(bool depth_write) {
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = BlendFactor::SrcAlpha;
  st.blend_dst = BlendFactor::OneMinusSrcAlpha;
  st.texture_enable = true;
  st.env_mode = TexEnvMode::Blend;
  st.depth_test = true;
  st.depth_func = CompareFunc::Less;
  st.depth_write = depth_write;
  st.min_filter = st.mag_filter = TexFilter::Linear;
  return st;
}

TEST(RasterPaths, FastEqualsReferenceOnRandomSplatStreams) {
  for (uint64_t seed : {1, 2, 3, 4}) {
    const DrawList dl = fast_path_stream(seed, 4000);
    for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8}) {
      RasterOptions ref;
      ref.path = RasterPath::Reference;
      ref.threads = 1;
      Framebuffer a(dl.width(), dl.height(), f);
      const RasterStats sa = rasterize(dl, a, ref);
      EXPECT_EQ(sa.fast_path_primitives, 0u);
      EXPECT_EQ(sa.paired_quads, 0u);
      for (RasterPath path : {RasterPath::Scalar, RasterPath::Simd, RasterPath::Wide}) {
        RasterOptions fast;
        fast.threads = 2;
        fast.tile_size = 32;
        fast.path = path;
        Framebuffer b(dl.width(), dl.height(), f);
        const RasterStats sb = rasterize(dl, b, fast);
        EXPECT_GT(sb.fast_path_primitives, sb.primitives / 2) << to_string(path) << ": the fast paths were not exercised";
        EXPECT_GT(sb.paired_quads, sb.primitives / 16) << to_string(path) << ": no quads were paired";
        EXPECT_EQ(sa.fragments, sb.fragments);
        if (!test::same_pixels(a, b))
          ADD_FAILURE() << "seed " << seed << " " << to_string(f) << " " << to_string(path) << ": "
                        << test::compare_renders(dl, f, ref, fast, "paths-" + std::to_string(seed));
      }
    }
  }
}

// Quads whose two triangles have different planes: the SIMD tiers draw
// both in one pass (quad kernels), each pixel with its own triangle's
// planes, and must give the bytes of drawing them one after the other.
// Jittered squares (no two planes the same bits), rotated and perspective
// ones, trapezoids whose halves differ in texture alignment, bowties and
// darts whose halves overlap (there the first half's fragment comes first).
TEST(RasterPaths, QuadKernelsDrawEachHalfWithItsOwnPlanes) {
  for (uint64_t seed : {11, 12}) {
    test::Rng rng{seed};
    DrawList dl(120, 90);
    dl.clear({{0.1f, 0.2f, 0.3f, 0.4f}, 0.9f, true, true});
    std::vector<uint8_t> texels(size_t(17) * 13 * 2);
    for (auto& v : texels) v = uint8_t(rng.index(256));
    const uint32_t tex = dl.upload_texture(Texture::from_u8(TexFormat::LuminanceAlpha, 17, 13, std::move(texels)));
    for (int i = 0; i < 3000; ++i) {
      if (i % 50 == 0) {
        PipelineState st;
        st.blend_enable = rng.coin(0.8);
        st.blend_src = rng.coin() ? BlendFactor::SrcAlpha : BlendFactor::One;
        st.blend_dst = BlendFactor::OneMinusSrcAlpha;
        st.depth_test = rng.coin(0.7);
        st.depth_func = CompareFunc::Less;
        st.depth_write = rng.coin(0.4);
        st.texture_enable = rng.coin(0.8);
        st.texture = tex;
        st.env_mode = rng.coin() ? TexEnvMode::Blend : TexEnvMode::Modulate;
        st.env_color = {rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), 1};
        st.min_filter = st.mag_filter = TexFilter::Linear;
        st.wrap_s = TexWrap(rng.index(3));
        st.wrap_t = TexWrap(rng.index(3));
        dl.set_state(st);
      }
      const float cx = rng.range(-5, 125), cy = rng.range(-5, 95), h = rng.range(0.5f, 12);
      const int kind = rng.index(6);
      float xs[4] = {cx - h, cx + h, cx + h, cx - h}, ys[4] = {cy - h, cy - h, cy + h, cy + h};
      if (kind == 1)  // a trapezoid: the top edge shorter
        xs[2] = cx + 0.4f * h, xs[3] = cx - 0.7f * h;
      if (kind == 2) std::swap(xs[2], xs[3]);  // a bowtie: the halves overlap
      if (kind == 3) xs[2] = cx - 0.5f * h, ys[2] = cy - 0.5f * h;  // a dart
      Vertex v[4];
      const float z = rng.range(0, 1), s0 = rng.range(-1, 1), t0 = rng.range(-1, 1);
      const float ss[4] = {s0, s0 + 1, s0 + 1, s0}, ts[4] = {t0, t0, t0 + 1, t0 + 1};
      for (int k = 0; k < 4; ++k) {
        // Sub-pixel jitter: the halves' planes are then different bits.
        v[k] = {xs[k] + rng.range(-0.3f, 0.3f), ys[k] + rng.range(-0.3f, 0.3f), z, 1, 0.8f, 0.4f, 0.6f, 0.7f, ss[k], ts[k]};
        if (kind == 0 && rng.coin()) v[k].x = xs[k], v[k].y = ys[k];  // exact squares too: aligned texture
        if (kind == 4) {  // rotated
          const float dx = xs[k] - cx, dy = ys[k] - cy;
          v[k].x = cx + 0.6f * dx - 0.8f * dy;
          v[k].y = cy + 0.8f * dx + 0.6f * dy;
        }
        if (kind == 5) {  // perspective, per-vertex colour and depth
          v[k].q = rng.range(0.4f, 2.5f);
          v[k].g = rng.range(0, 1);
          v[k].a = rng.range(0, 1);
          v[k].z = rng.range(0, 1);
        }
      }
      dl.quads(v);
    }
    for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8}) {
      RasterOptions ref;
      ref.path = RasterPath::Reference;
      Framebuffer a(dl.width(), dl.height(), f);
      const RasterStats sa = rasterize(dl, a, ref);
      RasterOptions scalar;
      scalar.path = RasterPath::Scalar;
      Framebuffer c(dl.width(), dl.height(), f);
      const uint64_t scalar_paired = rasterize(dl, c, scalar).paired_quads;
      EXPECT_TRUE(test::same_pixels(a, c)) << "scalar: " << test::first_difference(a, c);
      for (RasterPath path : {RasterPath::Simd, RasterPath::Wide}) {
        RasterOptions fast;
        fast.path = path;
        fast.threads = 2;
        fast.tile_size = 16;
        Framebuffer b(dl.width(), dl.height(), f);
        const RasterStats sb = rasterize(dl, b, fast);
        EXPECT_EQ(sa.fragments, sb.fragments);
        if (detail::cpu_has_simd()) {
          EXPECT_GT(sb.paired_quads, scalar_paired + 1000) << to_string(path) << ": the quad kernels were not exercised";
        }
        if (!test::same_pixels(a, b))
          ADD_FAILURE() << "seed " << seed << " " << to_string(f) << " " << to_string(path) << ": "
                        << test::compare_renders(dl, f, ref, fast, "quads-" + std::to_string(seed));
      }
    }
  }
}

// A quad kernel against its contract on halves whose planes differ far
// more than a real quad's (there they differ in the last bits only): the
// second half's texture, depth and colour planes are moved, so each lane's
// choice of triangle shows in every channel. Aligned (axis-aligned squares)
// and general (rotated) texture paths, both formats.
TEST(RasterPaths, QuadKernelTakesEachLanesOwnTriangle) {
  using namespace detail;
  if (!cpu_has_simd()) GTEST_SKIP() << "this CPU has no SIMD tier";
  test::Rng rng{21};
  std::vector<uint8_t> texels(size_t(16) * 16 * 2);
  for (auto& v : texels) v = uint8_t(rng.index(256));
  const Texture tex = Texture::from_u8(TexFormat::LuminanceAlpha, 16, 16, std::move(texels));
  PipelineState st = splat_state(false);
  st.env_color = {0.3f, 0.9f, 0.5f, 1};
  const PixelRect clip{0, 0, 63, 47};
  int drawn = 0;
  for (RasterPath path : {RasterPath::Simd, RasterPath::Wide}) {
    for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8}) {
      const StateKernels sk = select_kernels(st, &tex, f, path);
      ASSERT_NE(sk.quad, nullptr);
      for (int i = 0; i < 400; ++i) {
        const float cx = rng.range(4, 60), cy = rng.range(4, 44), h = rng.range(1, 14);
        const bool rotated = i % 2 == 1;
        Vertex v[4];
        const float xs[4] = {cx - h, cx + h, cx + h, cx - h}, ys[4] = {cy - h, cy - h, cy + h, cy + h};
        const float ss[4] = {0, 1, 1, 0}, ts[4] = {0, 0, 1, 1};
        for (int k = 0; k < 4; ++k) {
          v[k] = {xs[k], ys[k], 0.5f, 1, 0.9f, 0.6f, 0.3f, 0.8f, ss[k], ts[k]};
          if (rotated) {
            const float dx = xs[k] - cx, dy = ys[k] - cy;
            v[k].x = cx + 0.8f * dx - 0.6f * dy;
            v[k].y = cy + 0.6f * dx + 0.8f * dy;
          }
        }
        const Vertex* va[3] = {&v[0], &v[1], &v[2]};
        const Vertex* vb[3] = {&v[0], &v[2], &v[3]};
        TriangleSetup a, b;
        if (!setup_triangle(va, v[3], st, &tex, 64, 48, 0, a) || !setup_triangle(vb, v[3], st, &tex, 64, 48, 0, b))
          continue;
        b.s.c += rng.range(0.1f, 0.9f);
        b.t.c += rng.range(0.1f, 0.9f);
        b.z.c -= 0.25f;
        for (int k = 0; k < 4; ++k) b.color[k].c = rng.range(0, 1);
        Framebuffer want(64, 48, f), got(64, 48, f);
        for (Framebuffer* fb : {&want, &got}) {
          fb->clear_color({0.2f, 0.1f, 0.4f, 0.5f});
          fb->clear_depth(0.6f);
        }
        raster_triangle_reference(a, st, &tex, want, clip);
        raster_triangle_reference(b, st, &tex, want, clip);
        sk.quad(a, b, st, &tex, sk.taps, got, clip);
        ++drawn;
        ASSERT_TRUE(test::same_pixels(want, got))
            << to_string(path) << " " << to_string(f) << (rotated ? " rotated" : " aligned") << " quad " << i << ": "
            << test::first_difference(want, got);
      }
    }
  }
  EXPECT_GT(drawn, 1500);
}

// Each tier draws with its own table, so that the tier comparisons above
// really compare different code, wherever the CPU runs it.
TEST(RasterPaths, EachTierSelectsItsOwnKernels) {
  using namespace detail;
  const Texture tex = Texture::from_u8(TexFormat::LuminanceAlpha, 4, 4, std::vector<uint8_t>(32, 128));
  PipelineState st = splat_state(true);
  const size_t i = triangle_index(TexKind::LA_Blend, BlendKind::Over, DepthKind::LessWrite, false);
  EXPECT_EQ(select_kernels(st, &tex, ColorFormat::Float32, RasterPath::Reference).triangle, nullptr);
  EXPECT_EQ(select_kernels(st, &tex, ColorFormat::Float32, RasterPath::Scalar).triangle, kScalarTriangleKernels[i]);
  const TriangleRasterFn scalar = kScalarTriangleKernels[i];
  const TriangleRasterFn simd = cpu_has_simd() ? kSimdTriangleKernels[i] : scalar;
  const TriangleRasterFn wide = cpu_has_wide() ? kWideTriangleKernels[i] : simd;
  EXPECT_EQ(select_kernels(st, &tex, ColorFormat::Float32, RasterPath::Simd).triangle, simd);
  EXPECT_EQ(select_kernels(st, &tex, ColorFormat::Float32, RasterPath::Wide).triangle, wide);
  if (cpu_has_simd()) {
    EXPECT_NE(simd, scalar);
  }
  if (cpu_has_wide()) {
    EXPECT_NE(wide, simd);
  }
  // A class only the scalar tier covers falls back to it from both SIMD tiers.
  st.env_mode = TexEnvMode::Modulate;
  const Texture rgba = Texture::from_u8(TexFormat::Rgba, 2, 2, std::vector<uint8_t>(16, 200));
  const size_t j = triangle_index(TexKind::RGBA_Modulate, BlendKind::Over, DepthKind::LessWrite, false);
  EXPECT_EQ(select_kernels(st, &rgba, ColorFormat::Float32, RasterPath::Wide).triangle, kScalarTriangleKernels[j]);
  // Lines: smooth ones have a kernel in every tier; aliased ones in the
  // scalar and wide tiers (the simd tier takes the scalar one).
  for (bool smooth : {true, false}) {
    st.line_smooth = smooth;
    const size_t li = line_index(BlendKind::Over, DepthKind::LessWrite, false, smooth);
    const LineRasterFn line_scalar = kScalarLineKernels[li];
    const LineRasterFn line_simd = cpu_has_simd() && kSimdLineKernels[li] ? kSimdLineKernels[li] : line_scalar;
    const LineKernels& wide_table = smooth ? kWideLineKernels : kWideAliasedLineKernels;
    const LineRasterFn line_wide = cpu_has_wide() && wide_table[li] ? wide_table[li] : line_simd;
    EXPECT_EQ(select_kernels(st, nullptr, ColorFormat::Float32, RasterPath::Scalar).line, line_scalar);
    EXPECT_EQ(select_kernels(st, nullptr, ColorFormat::Float32, RasterPath::Simd).line, line_simd);
    EXPECT_EQ(select_kernels(st, nullptr, ColorFormat::Float32, RasterPath::Wide).line, line_wide);
    // Runs of lines at once: the wide tier's smooth lines only.
    EXPECT_EQ(select_kernels(st, nullptr, ColorFormat::Float32, RasterPath::Simd).lines, nullptr);
    EXPECT_EQ(select_kernels(st, nullptr, ColorFormat::Float32, RasterPath::Wide).lines,
              smooth && cpu_has_wide() ? kWideLineBatchKernels[li] : nullptr);
#if defined(__x86_64__)
    EXPECT_EQ(kWideLineBatchKernels[li] != nullptr, smooth);
    EXPECT_EQ(kWideLineKernels[li] != nullptr, smooth);
    EXPECT_EQ(kWideAliasedLineKernels[li] != nullptr, !smooth);
    EXPECT_EQ(kSimdLineKernels[li] != nullptr, smooth);
#endif
    if (cpu_has_wide()) {
      EXPECT_NE(line_wide, line_simd);
    }
  }
  if (!cpu_has_wide()) GTEST_SKIP() << "this CPU has no AVX-512: the wide tier ran as the simd tier";
}

// Smooth lines alone, the geometry the row kernel finds hardest: axis-aligned
// and 45-degree directions, ends on pixel edges and centres, sub-pixel and
// zero lengths, widths up to 6, and rows longer than the kernel's chunk
// (wide tiles). Every blend and depth class of the fast paths.
TEST(RasterPaths, SmoothLinesFastEqualsReference) {
  test::Rng rng{77};
  DrawList dl(300, 200);
  dl.clear({{0.1f, 0.2f, 0.3f, 0.5f}, 0.6f, true, true});
  const std::pair<BlendFactor, BlendFactor> blends[] = {{BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha},
                                                        {BlendFactor::One, BlendFactor::OneMinusSrcAlpha},
                                                        {BlendFactor::One, BlendFactor::One},
                                                        {BlendFactor::Zero, BlendFactor::OneMinusSrcAlpha}};
  for (int i = 0; i < 6000; ++i) {
    if (i % 50 == 0) {
      PipelineState st;
      st.line_smooth = true;
      st.blend_enable = rng.coin(0.85);
      std::tie(st.blend_src, st.blend_dst) = blends[rng.index(4)];
      st.depth_test = rng.coin(0.7);
      st.depth_func = CompareFunc::Less;
      st.depth_write = rng.coin(0.3);
      st.line_width = rng.coin(0.5) ? 1.0f : rng.range(0.25f, 6.0f);
      dl.set_state(st);
    }
    // Ends on the pixel grid, at centres, or anywhere.
    auto coord = [&](float lo, float hi) {
      const float v = rng.range(lo, hi);
      const int k = rng.index(3);
      return k == 0 ? std::floor(v) : k == 1 ? std::floor(v) + 0.5f : v;
    };
    const float x0 = coord(-20, 320), y0 = coord(-20, 220);
    const int dir = rng.index(5);
    const float ang = dir == 0 ? 0.0f : dir == 1 ? 1.5707963f : dir == 2 ? 0.78539816f : rng.range(0, 6.2831853f);
    const float len = rng.coin(0.05) ? 0.0f : rng.coin(0.1) ? rng.range(0, 1) : rng.coin(0.1) ? rng.range(60, 250) : rng.range(1, 20);
    float x1 = x0 + len * std::cos(ang), y1 = y0 + len * std::sin(ang);
    if (dir == 0) y1 = y0;
    if (dir == 1) x1 = x0;
    // Depth ties decide LESS: some lines lie exactly at the cleared depth,
    // some are drawn twice.
    const bool at_clear = rng.coin(0.1);
    const float z0 = at_clear ? 0.6f : rng.range(0, 1), z1 = at_clear ? 0.6f : rng.range(0, 1);
    const LineVertex a{x0, y0, z0, rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
    const LineVertex b{x1, y1, z1, rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
    dl.line(a, b);
    if (rng.coin(0.1)) dl.line(a, b);
  }
  for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8}) {
    RasterOptions ref;
    ref.path = RasterPath::Reference;
    Framebuffer a(dl.width(), dl.height(), f);
    const RasterStats sa = rasterize(dl, a, ref);
    for (RasterPath path : {RasterPath::Scalar, RasterPath::Simd, RasterPath::Wide})
      for (int tile : {16, 256}) {
        RasterOptions fast;
        fast.tile_size = tile;
        fast.path = path;
        Framebuffer b(dl.width(), dl.height(), f);
        const RasterStats sb = rasterize(dl, b, fast);
        EXPECT_GE(sb.fast_path_primitives, sb.primitives - sb.culled);  // counted per tile drawn
        EXPECT_EQ(sa.fragments, sb.fragments);
        if (!test::same_pixels(a, b))
          ADD_FAILURE() << to_string(f) << " " << to_string(path) << ", tile " << tile << ": "
                        << test::compare_renders(dl, f, ref, fast, "smooth-lines-" + std::to_string(tile));
      }
  }
}

// Smooth lines blended over, with the depth test on or off at random.
PipelineState smooth_over_state(test::Rng& rng) {
  PipelineState st;
  st.line_smooth = true;
  st.blend_enable = true;
  st.blend_src = BlendFactor::SrcAlpha;
  st.blend_dst = BlendFactor::OneMinusSrcAlpha;
  st.depth_test = rng.coin(0.5);
  st.depth_func = CompareFunc::Less;
  return st;
}

// Lines longer than kPreciseLineLength find their offsets in double
// (coverage_precise()); the wide tier computes them eight lanes at a time.
TEST(RasterPaths, LongSmoothLinesFastEqualsReference) {
  test::Rng rng{4096};
  DrawList dl(700, 500);
  dl.clear({{0.1f, 0.2f, 0.3f, 0.5f}, 0.6f, true, true});
  for (int i = 0; i < 1500; ++i) {
    if (i % 100 == 0) {
      PipelineState st = smooth_over_state(rng);
      st.line_width = rng.coin(0.5) ? 1.0f : rng.range(0.3f, 5.0f);
      dl.set_state(st);
    }
    const float x0 = rng.range(-50, 750), y0 = rng.range(-50, 550);
    const int dir = rng.index(4);
    const float ang = dir == 0 ? 0.0f : dir == 1 ? 1.5707963f : rng.range(0, 6.2831853f);
    const float len = rng.range(64.5f, 500.0f);
    const LineVertex a{x0, y0, rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
    const LineVertex b{x0 + len * std::cos(ang), y0 + len * std::sin(ang), rng.range(0, 1), rng.range(0, 1),
                       rng.range(0, 1), rng.range(0, 1), rng.range(0, 1)};
    dl.line(a, b);
  }
  for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8}) {
    RasterOptions ref;
    ref.path = RasterPath::Reference;
    Framebuffer a(dl.width(), dl.height(), f);
    const RasterStats sa = rasterize(dl, a, ref);
    for (RasterPath path : {RasterPath::Scalar, RasterPath::Simd, RasterPath::Wide}) {
      RasterOptions fast;
      fast.path = path;
      Framebuffer b(dl.width(), dl.height(), f);
      const RasterStats sb = rasterize(dl, b, fast);
      EXPECT_EQ(sa.fragments, sb.fragments) << to_string(path);
      if (!test::same_pixels(a, b))
        ADD_FAILURE() << to_string(f) << " " << to_string(path) << ": "
                      << test::compare_renders(dl, f, ref, fast, "long-smooth-lines");
    }
  }
}

// The wide tier clips sixteen end pixels at a time, assuming each clip cuts
// the pixel's polygon once (one exit, one entry); a polygon the rounding
// makes cross a plane more often takes the scalar clip. Slivers are where
// that happens: hair-thin and very short lines, directions a hair off an
// axis or a diagonal, ends on pixel corners and edges.
TEST(RasterPaths, SmoothLineSliversFastEqualsReference) {
  test::Rng rng{2718};
  DrawList dl(96, 64);
  dl.clear({{0.1f, 0.2f, 0.3f, 0.5f}, 0.6f, true, true});
  const float widths[] = {1e-4f, 1e-3f, 0.02f, 0.3f, 1.0f, 1.0f, 2.5f};
  for (int i = 0; i < 20000; ++i) {
    if (i % 400 == 0) {
      PipelineState st;
      st.line_smooth = true;
      st.blend_enable = true;
      st.blend_src = BlendFactor::One;
      st.blend_dst = BlendFactor::One;  // every fragment counts
      st.line_width = widths[rng.index(7)];
      dl.set_state(st);
    }
    auto coord = [&](float lo, float hi) {
      const float v = rng.range(lo, hi);
      const int k = rng.index(4);
      return k == 0 ? std::floor(v) : k == 1 ? std::floor(v) + 0.5f : k == 2 ? std::floor(v) + 1e-6f * float(rng.index(5)) : v;
    };
    const float x0 = coord(-2, 98), y0 = coord(-2, 66);
    const float eps = rng.coin(0.5) ? rng.range(-1e-6f, 1e-6f) : rng.range(-1e-3f, 1e-3f);
    const float ang = float(rng.index(8)) * 0.78539816f + (rng.coin(0.8) ? eps : rng.range(0, 6.2831853f));
    const float len = rng.coin(0.5) ? rng.range(1e-5f, 0.5f) : rng.range(0.5f, 6.0f);
    const LineVertex a{x0, y0, 0.5f, 0.01f, 0.02f, 0.03f, 0.01f};
    const LineVertex b{x0 + len * std::cos(ang), y0 + len * std::sin(ang), 0.5f, 0.01f, 0.02f, 0.03f, 0.01f};
    dl.line(a, b);
  }
  RasterOptions ref;
  ref.path = RasterPath::Reference;
  Framebuffer a(dl.width(), dl.height());
  const RasterStats sa = rasterize(dl, a, ref);
  for (RasterPath path : {RasterPath::Scalar, RasterPath::Simd, RasterPath::Wide}) {
    RasterOptions fast;
    fast.path = path;
    Framebuffer b(dl.width(), dl.height());
    const RasterStats sb = rasterize(dl, b, fast);
    EXPECT_EQ(sa.fragments, sb.fragments) << to_string(path);
    if (!test::same_pixels(a, b))
      ADD_FAILURE() << to_string(path) << ": " << test::compare_renders(dl, ColorFormat::Float32, ref, fast, "smooth-slivers");
  }
}

// The wide tier draws a run of lines at once, the pixels of several short
// lines in one group of lanes, each lane with its own line's values, and
// writes the fragments line by line. Short lines piled on a few pixels
// (as a line bundle's are), with over blending and depth, make any line
// written out of order, or any lane given a neighbour's values, change the
// bytes; long lines (their offsets in double) and lines of more candidates
// than one pass holds are mixed into the runs.
TEST(RasterPaths, RunsOfSmoothLinesDrawEachLineInOrder) {
  test::Rng rng{1995};
  DrawList dl(40, 40);
  dl.clear({{0.1f, 0.2f, 0.3f, 0.5f}, 0.6f, true, true});
  for (int i = 0; i < 12000; ++i) {
    if (i % 700 == 0) {
      PipelineState st = smooth_over_state(rng);
      st.depth_write = rng.coin(0.5);
      // Wide lines of 12 pixels: a long one has more candidates than a pass
      // holds, and goes on in the next.
      const int w = rng.index(10);
      st.line_width = w < 5 ? 1.0f : w < 8 ? rng.range(0.5f, 3.0f) : 12.0f;
      dl.set_state(st);
    }
    const float x0 = rng.range(8, 20), y0 = rng.range(8, 20), ang = rng.range(0, 6.2831853f);
    const int kind = rng.index(40);
    // Mostly a line bundle's 1-4 pixels; now and then a long line (beyond
    // kPreciseLineLength) or one across the image.
    const float len = kind == 0 ? rng.range(70.0f, 120.0f) : kind == 1 ? rng.range(20.0f, 40.0f) : rng.range(0.2f, 4.0f);
    const LineVertex a{x0, y0, rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), rng.range(0.2f, 1)};
    const LineVertex b{x0 + len * std::cos(ang), y0 + len * std::sin(ang), rng.range(0, 1), rng.range(0, 1),
                       rng.range(0, 1), rng.range(0, 1), rng.range(0.2f, 1)};
    dl.line(a, b);
  }
  // Every tier against the reference; tiles of 8 cut the runs short.
  for (ColorFormat f : {ColorFormat::Float32, ColorFormat::Unorm8})
    for (int tile : {8, 64}) {
      RasterOptions base;
      base.tile_size = tile;
      EXPECT_EQ(test::compare_tiers(dl, f, "smooth-line-runs-" + std::to_string(tile), base), "") << to_string(f);
    }
}

}  // namespace
