// A line's fragment list and its writers, for the wide tier's line kernels
// (private header of smooth_line_avx512.cpp and aliased_line_avx512.cpp).
//
// Include it only inside a REFSPLAT_TARGET_PUSH() region for AVX-512 F, BW,
// DQ and VL, after polygon16_avx512_p.h (its lane operations): everything
// here has internal linkage and that region's target.
#pragma once

namespace refsplat::detail {
namespace {  // NOLINT: internal linkage, compiled for the including region's ISA

// Fragments per pass, each list with room for one group past its end
// (groups store sixteen lanes).
constexpr int kPass = 512;

struct Fragments {
  alignas(64) int fx[kPass + 16], fy[kPass + 16];
  alignas(64) float fr[kPass + 16], fg[kPass + 16], fb[kPass + 16], fa[kPass + 16], fz[kPass + 16];
  int count = 0;
};

// line_color() and line_depth() at sixteen clamped parameters t, the alpha
// times `alpha_scale`.
struct LaneColours {
  V r, g, b, a, z;
};

// The same with each lane's own line's end colours and depths (c0, c1 the
// four channels, then the depth).
WIDE LaneColours line_colours(const V c0[5], const V c1[5], V t, V alpha_scale) {
  const V omt = sub(set1(1.0f), t);
  auto lerp = [&](int k) { return clamp01_w(add(mul(c0[k], omt), mul(c1[k], t))); };
  return {lerp(0), lerp(1), lerp(2), mul(lerp(3), alpha_scale), lerp(4)};
}

WIDE LaneColours line_colours(const LineSetup& l, V t, V alpha_scale) {
  const V c0[5] = {set1(l.c0[0]), set1(l.c0[1]), set1(l.c0[2]), set1(l.c0[3]), set1(l.z0)};
  const V c1[5] = {set1(l.c1[0]), set1(l.c1[1]), set1(l.c1[2]), set1(l.c1[3]), set1(l.z1)};
  return line_colours(c0, c1, t, alpha_scale);
}

// The lanes in `emit` with their colours, appended to the list in lane order.
WIDE void append_fragments(Fragments& f, __m512i xi, __m512i yi, const LaneColours& c, M emit) {
  const int n = f.count;
  _mm512_mask_compressstoreu_epi32(f.fx + n, emit, xi);
  _mm512_mask_compressstoreu_epi32(f.fy + n, emit, yi);
  _mm512_mask_compressstoreu_ps(f.fr + n, emit, c.r);
  _mm512_mask_compressstoreu_ps(f.fg + n, emit, c.g);
  _mm512_mask_compressstoreu_ps(f.fb + n, emit, c.b);
  _mm512_mask_compressstoreu_ps(f.fa + n, emit, c.a);
  _mm512_mask_compressstoreu_ps(f.fz + n, emit, c.z);
  f.count = n + __builtin_popcount(unsigned(emit));
}

// The fragment list through write_fragment<BL, DP>(), one at a time (8-bit
// framebuffers).
template <BlendKind BL, DepthKind DP>
struct ScalarWrites {
  Framebuffer& fb;
  WIDE void one(const Fragments& f, int k) const {
    const float c[4] = {f.fr[k], f.fg[k], f.fb[k], f.fa[k]};
    write_fragment<BL, DP>(fb, f.fx[k], f.fy[k], c, f.fz[k]);
  }
  WIDE void operator()(const Fragments& f) const {
    for (int k = 0; k < f.count; ++k) one(f, k);
  }
};

// write_fragment<BL, DP>() into a float framebuffer without a branch on
// the depth test: a fragment that fails it stores the values it loaded.
// Random depths fail half the time, and a mispredicted branch per fragment
// cost more than the stores.
template <BlendKind BL, DepthKind DP>
struct FloatWrites {
  float* depth;
  float* plane[4];
  size_t width;

  WIDE explicit FloatWrites(Framebuffer& fb)
      : depth(fb.depth_data()), plane{fb.plane_f32(0), fb.plane_f32(1), fb.plane_f32(2), fb.plane_f32(3)}, width(size_t(fb.width())) {}

  WIDE void one(const Fragments& f, int k) const {
    const size_t pixel = size_t(f.fy[k]) * width + size_t(f.fx[k]);
    const float z = f.fz[k];
    bool pass = true;
    if constexpr (DP != DepthKind::Off) {
      const float d = depth[pixel];
      pass = z < d;
      if constexpr (DP == DepthKind::LessWrite) depth[pixel] = pass ? z : d;
    }
    const float c[4] = {f.fr[k], f.fg[k], f.fb[k], f.fa[k]};
    for (int ch = 0; ch < 4; ++ch) {
      const float dst = plane[ch][pixel];
      float out = c[ch];
      if constexpr (BL == BlendKind::Over) out = blend_channel(c[ch], c[3], dst, 1.0f - c[3]);
      if constexpr (BL == BlendKind::PremultipliedOver) out = blend_channel(c[ch], 1.0f, dst, 1.0f - c[3]);
      if constexpr (BL == BlendKind::Add) out = blend_channel(c[ch], 1.0f, dst, 1.0f);
      if constexpr (BL == BlendKind::Absorb) out = blend_channel(c[ch], 0.0f, dst, 1.0f - c[3]);
      plane[ch][pixel] = pass ? out : dst;
    }
  }
  WIDE void operator()(const Fragments& f) const {
    for (int k = 0; k < f.count; ++k) one(f, k);
  }
};

}  // namespace
}  // namespace refsplat::detail
