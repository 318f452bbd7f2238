// The SIMD span kernels for the splatting states, written once against a
// lane-width abstraction O (private header): LUMINANCE_ALPHA textures (the
// footprint and icon textures) under BLEND or MODULATE, or untextured; over,
// premultiplied over, additive or no blending; depth off, or LESS with or
// without depth writes; float or 8-bit framebuffer. O::W pixels of a row at
// a time: 8 for the simd tier (fast_triangle_avx2.cpp), 16 for the wide tier
// (fast_triangle_avx512.cpp).
//
// Every lane performs the scalar reference's operations in the same order
// (mul and add kept separate, no FMA; floor, compares and selects exact), so
// the kernels agree with the reference bit for bit at every width
// (raster_paths_test).
//
// Include this header only inside a REFSPLAT_TARGET_PUSH() region
// (simd_target_p.h), after every other header: everything here is compiled for that region's ISA and
// has internal linkage, so no code of one width can be merged into callers
// on CPUs that lack it. O provides, for float vectors V, int vectors I and
// lane masks M:
//   set1 seti iota add sub mul div floor abs cvtt cvt iadd imul
//   lt gt le select(m, a, b) = m ? a : b, both none all first(valid)
//   load(p, m, full) store(p, m, v, full)  (full: every lane, unmasked)
//   load_taps(data_l, off_l, data_r, off_r, left, valid, e)  lanes k < left read
//     data_l + off_l[k], the others data_r + off_r[k]; e[0..7] = t00L t00A t10L t10A t01L t01A t11L t11A
//   load_taps(data, off, e)  the same with every lane's offset in a register
//   load_u8(p, valid) store_u8(p, old, result, pass, valid)
// Texels come from the bilinear tap table: one 32-byte load per pixel (the 8
// values of its 2x2 LA taps), transposed into one register per tap and
// channel. Gathers measured slower here (PERF-NOTES).
#pragma once

#include <cstdint>
#include <utility>

#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/texture_sample_p.h"
#include "raster/texture_taps_p.h"
#include "raster/tile_raster_p.h"

namespace refsplat::detail {
namespace {  // NOLINT: one copy per including tier, compiled for its ISA

enum class SimdTex { None, LA_Blend, LA_Modulate };

template <class O>
REFSPLAT_ALWAYS_INLINE inline typename O::V clamp01_v(typename O::V v) {
  // v > 0 ? (v < 1 ? v : 1) : 0, NaN -> 0, exactly as clamp01().
  const auto one = O::set1(1.0f), zero = O::set1(0.0f);
  return O::select(O::gt(v, zero), O::select(O::lt(v, one), v, one), zero);
}

// wrap_coordinate() for a group of lanes.
template <class O>
REFSPLAT_ALWAYS_INLINE inline typename O::V wrap_coordinate_v(typename O::V s, TexWrap wrap, int n) {
  s = O::select(O::le(O::abs(s), O::set1(3.0e38f)), s, O::set1(0.0f));
  switch (wrap) {
    case TexWrap::Repeat:
      return O::sub(s, O::floor(s));
    case TexWrap::Clamp: {
      const auto hi = O::select(O::gt(s, O::set1(1.0f)), O::set1(1.0f), s);
      return O::select(O::lt(s, O::set1(0.0f)), O::set1(0.0f), hi);
    }
    case TexWrap::ClampToEdge: {
      const float lo_s = 1.0f / float(2 * n);
      const auto lo = O::set1(lo_s), hi = O::set1(1.0f - lo_s);
      const auto h = O::select(O::gt(s, hi), hi, s);
      return O::select(O::lt(s, lo), lo, h);
    }
  }
  return s;
}

// linear_axis_raw() for a group of lanes.
template <class O>
REFSPLAT_ALWAYS_INLINE inline void linear_axis_v(typename O::V s, TexWrap wrap, int n, typename O::I& raw,
                                                 typename O::V& alpha) {
  const auto u = O::mul(wrap_coordinate_v<O>(s, wrap, n), O::set1(float(n)));
  const auto a = O::sub(u, O::set1(0.5f));
  const auto fl = O::floor(a);
  alpha = O::sub(a, fl);
  raw = O::cvtt(fl);
}

template <class O, BlendKind BL>
REFSPLAT_ALWAYS_INLINE inline typename O::V blend_v(typename O::V c, typename O::V d, typename O::V a,
                                                    typename O::V na) {
  const auto one = O::set1(1.0f);
  if constexpr (BL == BlendKind::Over) return O::add(O::mul(c, a), O::mul(d, na));
  if constexpr (BL == BlendKind::PremultipliedOver) return O::add(O::mul(c, one), O::mul(d, na));
  if constexpr (BL == BlendKind::Add) return O::add(O::mul(c, one), O::mul(d, one));
  if constexpr (BL == BlendKind::Absorb) return O::add(O::mul(c, O::set1(0.0f)), O::mul(d, na));
  return c;
}

// The per-lane choice between a quad's two triangles (raster_spans()):
// lanes in `left` take the left triangle's value. A lone triangle has one
// side only, and every pick is a broadcast.
template <class O, bool kQuad>
struct Sides {
  using V = typename O::V;
  using M = typename O::M;
  M left;
  REFSPLAT_ALWAYS_INLINE V pick(float l, float r) const {
    if constexpr (kQuad)
      return O::select(left, O::set1(l), O::set1(r));
    else
      return O::set1(l);
  }
  REFSPLAT_ALWAYS_INLINE V pick(V l, V r) const {
    if constexpr (kQuad)
      return O::select(left, l, r);
    else
      return l;
  }
  // A plane at the lanes' offsets, ((c + dx * X) + dy * Y), with each
  // lane's own triangle's coefficients.
  REFSPLAT_ALWAYS_INLINE V plane(const Plane& l, const Plane& r, V X, V Y) const {
    return O::add(O::add(pick(l.c, r.c), O::mul(pick(l.dx, r.dx), X)), O::mul(pick(l.dy, r.dy), Y));
  }
};

// The span loops of one triangle (kQuad false: ta, whose spans may be a
// paired quad's, one set of planes) or of a quad's two triangles (ta, tb)
// drawn together, each lane with its own triangle's planes. The callers
// have checked what both triangles must share: the filter, perspective,
// alignment of the texture and constancy of the colour.
template <class O, SimdTex TX, BlendKind BL, DepthKind DP, bool U8, bool kQuad>
uint64_t raster_spans(const TriangleSetup& ta, const TriangleSetup& tb, const PipelineState& st, const Texture* tex,
                      const TapTable* taps, Framebuffer& fb, const PixelRect& r) {
  using V = typename O::V;
  using I = typename O::I;
  using M = typename O::M;
  constexpr int W = O::W;
  constexpr int kSides = kQuad ? 2 : 1;
  constexpr bool kTextured = TX != SimdTex::None;
  const TriangleSetup* tri[2] = {&ta, &tb};

  const bool perspective = ta.color_perspective || ta.tex_perspective;
  bool constant_color = !ta.color_perspective;
  for (int k = 0; k < 4; ++k) constant_color = constant_color && ta.color[k].dx == 0 && ta.color[k].dy == 0;
  const bool aligned = kTextured && !ta.tex_perspective && ta.s.dy == 0 && ta.t.dx == 0;
  const int tw = kTextured ? tex->width() : 1, th = kTextured ? tex->height() : 1;
  const int stride = kTextured ? taps->stride : 0;  // 8 floats for LA
  const int row_entries = tw + 1;

  // Aligned textures: the column taps once per column and triangle (a clip
  // rectangle is at most one tile wide), padded with zeros to whole groups
  // for the lanes past a span, which are never stored.
  alignas(64) int col_off[kSides][kMaxTileSize + W];
  alignas(64) float col_w0[kSides][kMaxTileSize + W], col_w1[kSides][kMaxTileSize + W];
  if (aligned) {
    for (int side = 0; side < kSides; ++side) {
      for (int px = r.x0; px <= r.x1; ++px) {
        const float X = (float(px) + 0.5f) - tri[side]->x0;
        int raw;
        float alpha;
        linear_axis_raw(tri[side]->s.at(X, 0.0f), st.wrap_s, tw, raw, alpha);
        col_off[side][px - r.x0] = (raw + 1) * stride;
        col_w1[side][px - r.x0] = alpha;
        col_w0[side][px - r.x0] = 1.0f - alpha;
      }
      for (int i = r.x1 - r.x0 + 1; i < r.x1 - r.x0 + W; ++i) col_off[side][i] = 0, col_w0[side][i] = col_w1[side][i] = 0.0f;
    }
  }

  const V iota = O::iota(), one = O::set1(1.0f);
  float cconst[2][4];
  for (int side = 0; side < kSides; ++side)
    for (int k = 0; k < 4; ++k) cconst[side][k] = clamp01(tri[side]->color[k].c);
  V env[3];
  for (int k = 0; k < 3; ++k) env[k] = O::set1(st.env_color[k]);
  const size_t w = size_t(fb.width());
  float* depth = fb.depth_data();
  float* plane[4] = {nullptr, nullptr, nullptr, nullptr};
  uint8_t* plane8[4] = {nullptr, nullptr, nullptr, nullptr};
  for (int k = 0; k < 4; ++k) {
    if constexpr (U8)
      plane8[k] = fb.plane_u8(k);
    else
      plane[k] = fb.plane_f32(k);
  }
  const float* tap_data = kTextured ? taps->data.data() : nullptr;

  uint64_t n = 0;
  for (int py = r.y0; py <= r.y1; ++py) {
    QuadRowSpan spans[2];
    int nspans;
    if constexpr (kQuad) {
      nspans = quad_row_spans(ta, tb, py, r.x0, r.x1, spans);
    } else {
      int los[2], his[2];
      nspans = triangle_row_spans(ta, py, r.x0, r.x1, los, his);
      for (int sp = 0; sp < nspans; ++sp) spans[sp] = {los[sp], his[sp], his[sp] + 1, true};
    }
    if (nspans == 0) continue;
    float Ys[2];
    int row_base[2] = {0, 0};
    float beta[2] = {1.0f, 1.0f}, nbeta[2] = {1.0f, 1.0f};  // rw1, rw0 of each side
    for (int side = 0; side < kSides; ++side) {
      Ys[side] = (float(py) + 0.5f) - tri[side]->y0;
      if (aligned) {
        int raw;
        linear_axis_raw(tri[side]->t.at(0.0f, Ys[side]), st.wrap_t, th, raw, beta[side]);
        row_base[side] = (raw + 1) * row_entries * stride;
        nbeta[side] = 1.0f - beta[side];
      }
    }
    for (int sp = 0; sp < nspans; ++sp) {
      const int lo = spans[sp].lo, hi = spans[sp].hi, cut = spans[sp].cut;
      // Side indices of the span's left and right parts.
      const int li = kQuad && !spans[sp].left_a ? 1 : 0, ri = kQuad ? 1 - li : 0;
      const TriangleSetup& tl = *tri[li];
      const TriangleSetup& tr = *tri[ri];
      for (int px = lo; px <= hi; px += W) {
        const int valid = hi - px + 1 < W ? hi - px + 1 : W;
        const bool whole = valid == W;
        const M lanes = O::first(valid);
        // Lanes before `cut` are the left triangle's.
        const int left = kQuad ? (cut - px < 0 ? 0 : cut - px < W ? cut - px : W) : W;
        const Sides<O, kQuad> side{kQuad ? O::first(left) : lanes};
        const size_t pixel = size_t(py) * w + size_t(px);
        const V X = O::sub(O::add(O::add(O::set1(float(px)), iota), O::set1(0.5f)), side.pick(tl.x0, tr.x0));
        const V Y = side.pick(Ys[li], Ys[ri]);
        n += uint64_t(valid);
        M pass = lanes;
        if constexpr (DP != DepthKind::Off) {
          const V z = clamp01_v<O>(side.plane(tl.z, tr.z, X, Y));
          const V d = O::load(depth + pixel, lanes, whole);
          pass = O::both(pass, O::lt(z, d));
          if (O::none(pass)) continue;
          if constexpr (DP == DepthKind::LessWrite) O::store(depth + pixel, pass, z, O::all(pass));
        }
        V c[4];
        if (constant_color) {
          for (int k = 0; k < 4; ++k) c[k] = side.pick(cconst[li][k], cconst[ri][k]);
        } else {
          const V wq = perspective ? O::div(one, side.plane(tl.q, tr.q, X, Y)) : one;
          for (int k = 0; k < 4; ++k) {
            const V ck = side.plane(tl.color[k], tr.color[k], X, Y);
            c[k] = clamp01_v<O>(ta.color_perspective ? O::mul(ck, wq) : ck);
          }
        }
        if constexpr (kTextured) {
          // Each lane's tap entry: base + off[lane] of its side. Aligned
          // textures read the column tables as they are; the others' offsets
          // are taken out of their register (a vector store of offsets
          // reloaded lane by lane would wait on store forwarding at every
          // group).
          V e[8];
          V cw0, cw1, rw0, rw1;
          if (aligned) {
            const int col = px - r.x0;
            O::load_taps(tap_data + row_base[li], col_off[li] + col, tap_data + row_base[ri], col_off[ri] + col, left,
                         valid, e);
            cw0 = side.pick(O::load(col_w0[li] + col, lanes, true), O::load(col_w0[ri] + col, lanes, true));
            cw1 = side.pick(O::load(col_w1[li] + col, lanes, true), O::load(col_w1[ri] + col, lanes, true));
            rw0 = side.pick(nbeta[li], nbeta[ri]);
            rw1 = side.pick(beta[li], beta[ri]);
          } else {
            V s = side.plane(tl.s, tr.s, X, Y), tt = side.plane(tl.t, tr.t, X, Y);
            if (ta.tex_perspective) {
              const V wq = O::div(one, side.plane(tl.q, tr.q, X, Y));
              s = O::mul(s, wq);
              tt = O::mul(tt, wq);
            }
            I si, ti;
            V a, b;
            linear_axis_v<O>(s, st.wrap_s, tw, si, a);
            linear_axis_v<O>(tt, st.wrap_t, th, ti, b);
            cw1 = a;
            cw0 = O::sub(one, a);
            rw1 = b;
            rw0 = O::sub(one, b);
            const I one_i = O::seti(1);
            const I entry = O::iadd(O::imul(O::iadd(ti, one_i), O::seti(row_entries)), O::iadd(si, one_i));
            O::load_taps(tap_data, O::imul(entry, O::seti(stride)), e);
          }
          const V w00 = O::mul(cw0, rw0), w10 = O::mul(cw1, rw0);
          const V w01 = O::mul(cw0, rw1), w11 = O::mul(cw1, rw1);
          const V L = O::add(O::add(O::add(O::mul(w00, e[0]), O::mul(w10, e[2])), O::mul(w01, e[4])), O::mul(w11, e[6]));
          const V A = O::add(O::add(O::add(O::mul(w00, e[1]), O::mul(w10, e[3])), O::mul(w01, e[5])), O::mul(w11, e[7]));
          if constexpr (TX == SimdTex::LA_Blend) {
            const V nl = O::sub(one, L);
            for (int k = 0; k < 3; ++k) c[k] = O::add(O::mul(c[k], nl), O::mul(env[k], L));
          } else {
            for (int k = 0; k < 3; ++k) c[k] = O::mul(c[k], L);
          }
          c[3] = O::mul(c[3], A);
        }
        const V a = c[3], na = O::sub(one, c[3]);
        if constexpr (U8) {
          // The 8-bit framebuffer: dst = c / 255 and the store's
          // floor(clamp01(v) * 255 + 1/2), lane by lane as float_to_unorm8()
          // and kUnorm8ToFloat do it.
          for (int k = 0; k < 4; ++k) {
            uint8_t* p8 = plane8[k] + pixel;
            const I old8 = O::load_u8(p8, valid);
            V out = c[k];
            if constexpr (BL != BlendKind::None)
              out = blend_v<O, BL>(c[k], O::div(O::cvt(old8), O::set1(255.0f)), a, na);
            const V q = O::add(O::mul(clamp01_v<O>(out), O::set1(255.0f)), O::set1(0.5f));
            O::store_u8(p8, old8, O::cvtt(q), pass, valid);
          }
          continue;
        }
        // Whole groups where every lane passes use plain loads and stores.
        const bool full = O::all(pass);
        for (int k = 0; k < 4; ++k) {
          V out = c[k];
          if constexpr (BL != BlendKind::None) out = blend_v<O, BL>(c[k], O::load(plane[k] + pixel, lanes, full), a, na);
          O::store(plane[k] + pixel, pass, out, full);
        }
      }
    }
  }
  return n;
}

// True when the kernels draw triangle t (else the reference does): they
// cover LINEAR filtering only, and NEAREST triangles and those whose
// fragments choose their filter take the reference.
template <SimdTex TX>
bool simd_draws(const TriangleSetup& t) {
  return TX == SimdTex::None || (t.filter == TexFilter::Linear && !t.filter_per_fragment);
}

template <class O, SimdTex TX, BlendKind BL, DepthKind DP, bool U8>
uint64_t raster_simd(const TriangleSetup& t, const PipelineState& st, const Texture* tex, const TapTable* taps,
                     Framebuffer& fb, const PixelRect& clip) {
  if (!simd_draws<TX>(t)) return raster_triangle_reference(t, st, tex, fb, clip);
  const PixelRect r = intersect(t.box, clip);
  if (r.empty()) return 0;
  return raster_spans<O, TX, BL, DP, U8, false>(t, t, st, tex, taps, fb, r);
}

// What raster_spans() takes from the first triangle for both: the two
// must agree on it to be drawn together.
template <SimdTex TX>
bool same_kernel_shape(const TriangleSetup& a, const TriangleSetup& b) {
  auto constant = [](const TriangleSetup& t) {
    bool c = !t.color_perspective;
    for (int k = 0; k < 4; ++k) c = c && t.color[k].dx == 0 && t.color[k].dy == 0;
    return c;
  };
  auto aligned = [](const TriangleSetup& t) { return !t.tex_perspective && t.s.dy == 0 && t.t.dx == 0; };
  return a.color_perspective == b.color_perspective && a.tex_perspective == b.tex_perspective &&
         constant(a) == constant(b) && (TX == SimdTex::None || aligned(a) == aligned(b)) && simd_draws<TX>(a) &&
         simd_draws<TX>(b);
}

// A quad's two triangles: together where they share the kernel's shape,
// else one after the other (the same bytes either way).
template <class O, SimdTex TX, BlendKind BL, DepthKind DP, bool U8>
uint64_t raster_simd_quad(const TriangleSetup& a, const TriangleSetup& b, const PipelineState& st, const Texture* tex,
                          const TapTable* taps, Framebuffer& fb, const PixelRect& clip) {
  if (!same_kernel_shape<TX>(a, b))
    return raster_simd<O, TX, BL, DP, U8>(a, st, tex, taps, fb, clip) +
           raster_simd<O, TX, BL, DP, U8>(b, st, tex, taps, fb, clip);
  const PixelRect r = intersect(bounding(a.box, b.box), clip);
  if (r.empty()) return 0;
  return raster_spans<O, TX, BL, DP, U8, true>(a, b, st, tex, taps, fb, r);
}

// The kernels cover untextured and LUMINANCE_ALPHA classes; the others
// have no SIMD entry (select_kernels() then takes the next tier).
constexpr SimdTex simd_tex(TexKind k) {
  return k == TexKind::None ? SimdTex::None : k == TexKind::LA_Blend ? SimdTex::LA_Blend : SimdTex::LA_Modulate;
}
constexpr bool simd_covers(TexKind k) {
  return k == TexKind::None || k == TexKind::LA_Blend || k == TexKind::LA_Modulate;
}

template <class O, size_t I>
constexpr TriangleRasterFn simd_entry() {
  if constexpr (simd_covers(triangle_key_tex(I)))
    return &raster_simd<O, simd_tex(triangle_key_tex(I)), triangle_key_blend(I), triangle_key_depth(I),
                        triangle_key_u8(I)>;
  else
    return nullptr;
}

template <class O, size_t I>
constexpr QuadRasterFn simd_quad_entry() {
  if constexpr (simd_covers(triangle_key_tex(I)))
    return &raster_simd_quad<O, simd_tex(triangle_key_tex(I)), triangle_key_blend(I), triangle_key_depth(I),
                             triangle_key_u8(I)>;
  else
    return nullptr;
}

template <class O, size_t... I>
constexpr TriangleKernels make_simd_table(std::index_sequence<I...>) {
  return {simd_entry<O, I>()...};
}

template <class O, size_t... I>
constexpr QuadKernels make_simd_quad_table(std::index_sequence<I...>) {
  return {simd_quad_entry<O, I>()...};
}

}  // namespace
}  // namespace refsplat::detail
