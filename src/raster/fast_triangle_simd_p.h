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
//   min(a, b) = a < b ? a : b, max(a, b) = a > b ? a : b  (x86 MINPS and
//     MAXPS: b whenever the compare is false, NaN and equal zeros included)
//   lt gt le select(m, a, b) = m ? a : b, both either but(a, b) = a & ~b,
//   none all first(n) (lanes 0..n-1, n in 0..W)
//   load(p, m, full) store(p, m, v, full)  (full: every lane, unmasked)
//   load_into(v, p, m)  v with the lanes of m loaded from p
//   load_taps(data_l, off_l, data_r, off_r, left, valid, e)  lanes k < left read
//     data_l + off_l[k], the others data_r + off_r[k]; e[0..7] = t00L t00A t01L t01A t10L t10A t11L t11A
//     (t<di><dj>: the texel di columns and dj rows on from (i, j); TapTable's order)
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
  // v > 0 ? (v < 1 ? v : 1) : 0, NaN -> 0, exactly as clamp01(), in two
  // operations instead of two compares and two blends: m = min(1, v) is
  // (1 < v) ? 1 : v, so v itself when v is NaN, below 1 or a zero; then
  // max(m, 0) is m > 0 ? m : 0, which is 0 exactly when v is not above 0
  // (NaN and -0 included: +0 as clamp01() gives).
  return O::max(O::min(O::set1(1.0f), v), O::set1(0.0f));
}

// wrap_coordinate() for a group of lanes.
template <class O>
REFSPLAT_ALWAYS_INLINE inline typename O::V wrap_coordinate_v(typename O::V s, TexWrap wrap, int n) {
  s = O::select(O::le(O::abs(s), O::set1(3.0e38f)), s, O::set1(0.0f));
  switch (wrap) {
    case TexWrap::Repeat:
      return O::sub(s, O::floor(s));
    // s > hi ? hi : s is min(hi, s); then s < lo ? lo : h is max(lo, h),
    // as h is s itself whenever s < lo <= hi (s is finite here).
    case TexWrap::Clamp:
      return O::max(O::set1(0.0f), O::min(O::set1(1.0f), s));
    case TexWrap::ClampToEdge: {
      const float lo_s = 1.0f / float(2 * n);
      return O::max(O::set1(lo_s), O::min(O::set1(1.0f - lo_s), s));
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
// lanes in `is_a` take triangle a's value, the others b's. A lone triangle
// has one side only, and every pick is a broadcast of a's.
template <class O, bool kQuad>
struct Sides {
  using V = typename O::V;
  using M = typename O::M;
  M is_a;
  REFSPLAT_ALWAYS_INLINE V pick(float a, float b) const {
    if constexpr (kQuad)
      return O::select(is_a, O::set1(a), O::set1(b));
    else
      return O::set1(a);
  }
  REFSPLAT_ALWAYS_INLINE V pick(V a, V b) const {
    if constexpr (kQuad)
      return O::select(is_a, a, b);
    else
      return a;
  }
  // A plane at the lanes' offsets, ((c + dx * X) + dy * Y), with each
  // lane's own triangle's coefficients.
  REFSPLAT_ALWAYS_INLINE V plane(const Plane& a, const Plane& b, V X, V Y) const {
    return O::add(O::add(pick(a.c, b.c), O::mul(pick(a.dx, b.dx), X)), O::mul(pick(a.dy, b.dy), Y));
  }
};

// The pixels of one group: up to kMaxParts pieces of row spans, piece k
// in the lanes of mask[k], its lane j being framebuffer pixel at[k] + j.
// Its float framebuffer values are read and written piece by piece, each
// with a masked load or store (the masked-out lanes are not accessed).
template <class O>
struct GroupPixels {
  using V = typename O::V;
  using M = typename O::M;
  static constexpr int kMaxParts = 4;
  ptrdiff_t at[kMaxParts];  // the framebuffer index lane 0 stands for
  M mask[kMaxParts];
  int parts = 0;
  int valid = 0;  // lanes 0..valid-1 are pixels

  // Plane p moved to lane 0 of piece k (an address, not a pointer into
  // the plane: lane 0 may stand for a pixel before the plane's first).
  template <class T>
  static T* shifted(T* p, ptrdiff_t at) {
    return reinterpret_cast<T*>(reinterpret_cast<uintptr_t>(p) + uintptr_t(at) * sizeof(T));
  }
  REFSPLAT_ALWAYS_INLINE V load(const float* p, M lanes, bool whole) const {
    if (parts == 1) return O::load(shifted(p, at[0]), lanes, whole);
    V v = O::load(shifted(p, at[0]), mask[0], false);
    for (int k = 1; k < parts; ++k) v = O::load_into(v, shifted(p, at[k]), mask[k]);
    return v;
  }
  REFSPLAT_ALWAYS_INLINE void store(float* p, M pass, V v, bool full) const {
    if (parts == 1) return O::store(shifted(p, at[0]), pass, v, full);
    for (int k = 0; k < parts; ++k) O::store(shifted(p, at[k]), O::both(pass, mask[k]), v, false);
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
  const int stride = kTextured ? taps->stride : 0;  // 4 floats for LA (see TapTable)
  const int row_entries = kTextured ? taps->row_entries : 0;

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

  // The row spans in order, and the next pixel to draw: next_span() moves
  // on to the next span (and row) when the current one is used up.
  QuadRowSpan spans[2];
  int nspans = 0, si = 0, py = r.y0 - 1, next_px = 0;
  int row_base[2] = {0, 0};
  float beta[2] = {1.0f, 1.0f}, nbeta[2] = {1.0f, 1.0f};  // rw1, rw0 of each side's row (aligned)
  const auto next_span = [&]() {
    while (si >= nspans) {
      if (++py > r.y1) return false;
      si = 0;
      if constexpr (kQuad) {
        nspans = quad_row_spans(ta, tb, py, r.x0, r.x1, spans);
      } else {
        int los[2], his[2];
        nspans = triangle_row_spans(ta, py, r.x0, r.x1, los, his);
        for (int sp = 0; sp < nspans; ++sp) spans[sp] = {los[sp], his[sp], his[sp] + 1, true};
      }
      if (nspans > 0) next_px = spans[0].lo;
      if (aligned && nspans > 0) {
        for (int side = 0; side < kSides; ++side) {
          int raw;
          linear_axis_raw(tri[side]->t.at(0.0f, (float(py) + 0.5f) - tri[side]->y0), st.wrap_t, th, raw, beta[side]);
          row_base[side] = (raw + 1) * row_entries * stride;
          nbeta[side] = 1.0f - beta[side];
        }
      }
    }
    return true;
  };
  // Groups take their pixels from the spans in order. Where each lane finds
  // its texels on its own (not screen-aligned) in a float framebuffer, a
  // group that a span leaves short goes on with the next rows' spans, up to
  // GroupPixels::kMaxParts pieces, so that a small splat's rows fill whole
  // groups instead of one and a remainder each. Every lane's values come
  // from its own X and Y, so the bits are those of drawing row by row. Two
  // spans of one row never share a group: a quad folded over itself has
  // two that overlap, and the pixel must see a's fragment blended before
  // b's is.
  const bool pack = !U8 && !aligned;
  const V half = O::set1(0.5f);
  constexpr int kB = kQuad ? 1 : 0;  // b's index in the per-side tables

  uint64_t n = 0;
  while (next_span()) {
    GroupPixels<O> g;
    M is_a = O::first(0);
    V x_base = O::set1(0.0f), y_base = O::set1(0.0f);  // each lane's px - lane and py, as floats
    const QuadRowSpan first_span = spans[si];
    const int first_px = next_px;
    for (;;) {
      const QuadRowSpan& span = spans[si];
      const int take = span.hi - next_px + 1 < W - g.valid ? span.hi - next_px + 1 : W - g.valid;
      const M part = O::but(O::first(g.valid + take), O::first(g.valid));
      if constexpr (kQuad) {
        // Pixels before the cut are the left triangle's.
        const int left = span.cut - next_px < 0 ? 0 : span.cut - next_px < take ? span.cut - next_px : take;
        const M left_lanes = O::but(O::first(g.valid + left), O::first(g.valid));
        is_a = O::either(is_a, span.left_a ? left_lanes : O::but(part, left_lanes));
      }
      x_base = O::select(part, O::set1(float(next_px - g.valid)), x_base);
      y_base = O::select(part, O::set1(float(py)), y_base);
      g.at[g.parts] = ptrdiff_t(py) * ptrdiff_t(w) + ptrdiff_t(next_px - g.valid);
      g.mask[g.parts] = part;
      ++g.parts;
      g.valid += take;
      next_px += take;
      if (next_px > span.hi && ++si < nspans) next_px = spans[si].lo;
      if (!pack || g.valid > W / 2 || g.parts == GroupPixels<O>::kMaxParts) break;
      const int row = py;
      if (!next_span() || py == row) break;
    }
    const int valid = g.valid;
    const bool whole = valid == W;
    const M lanes = O::first(valid);
    const Sides<O, kQuad> side{kQuad ? is_a : lanes};
    const V X = O::sub(O::add(O::add(x_base, iota), half), side.pick(ta.x0, tb.x0));
    const V Y = O::sub(O::add(y_base, half), side.pick(ta.y0, tb.y0));
    n += uint64_t(valid);
    M pass = lanes;
    if constexpr (DP != DepthKind::Off) {
      const V z = clamp01_v<O>(side.plane(ta.z, tb.z, X, Y));
      const V d = g.load(depth, lanes, whole);
      pass = O::both(pass, O::lt(z, d));
      if (O::none(pass)) continue;
      if constexpr (DP == DepthKind::LessWrite) g.store(depth, pass, z, O::all(pass));
    }
    V c[4];
    if (constant_color) {
      for (int k = 0; k < 4; ++k) c[k] = side.pick(cconst[0][k], cconst[kB][k]);
    } else {
      const V wq = perspective ? O::div(one, side.plane(ta.q, tb.q, X, Y)) : one;
      for (int k = 0; k < 4; ++k) {
        const V ck = side.plane(ta.color[k], tb.color[k], X, Y);
        c[k] = clamp01_v<O>(ta.color_perspective ? O::mul(ck, wq) : ck);
      }
    }
    if constexpr (kTextured) {
      // Each lane's tap entry: base + off[lane] of its side. Aligned
      // textures read the column tables as they are (their groups are one
      // span's: one row, left lanes the left triangle's); the others'
      // offsets are taken out of their register (a vector store of offsets
      // reloaded lane by lane would wait on store forwarding at every
      // group).
      V e[8];
      V cw0, cw1, rw0, rw1;
      if (aligned) {
        const int col = first_px - r.x0;
        const int li = kQuad && !first_span.left_a ? 1 : 0, ri = kQuad ? 1 - li : 0;
        const int cut = first_span.cut - first_px;
        const int left = kQuad ? (cut < 0 ? 0 : cut < W ? cut : W) : W;
        O::load_taps(tap_data + row_base[li], col_off[li] + col, tap_data + row_base[ri], col_off[ri] + col, left,
                     valid, e);
        cw0 = side.pick(O::load(col_w0[0] + col, lanes, true), O::load(col_w0[kB] + col, lanes, true));
        cw1 = side.pick(O::load(col_w1[0] + col, lanes, true), O::load(col_w1[kB] + col, lanes, true));
        rw0 = side.pick(nbeta[0], nbeta[kB]);
        rw1 = side.pick(beta[0], beta[kB]);
      } else {
        V s = side.plane(ta.s, tb.s, X, Y), tt = side.plane(ta.t, tb.t, X, Y);
        if (ta.tex_perspective) {
          const V wq = O::div(one, side.plane(ta.q, tb.q, X, Y));
          s = O::mul(s, wq);
          tt = O::mul(tt, wq);
        }
        I si_, ti;
        V a, b;
        linear_axis_v<O>(s, st.wrap_s, tw, si_, a);
        linear_axis_v<O>(tt, st.wrap_t, th, ti, b);
        cw1 = a;
        cw0 = O::sub(one, a);
        rw1 = b;
        rw0 = O::sub(one, b);
        const I one_i = O::seti(1);
        const I entry = O::iadd(O::imul(O::iadd(ti, one_i), O::seti(row_entries)), O::iadd(si_, one_i));
        O::load_taps(tap_data, O::imul(entry, O::seti(stride)), e);
      }
      const V w00 = O::mul(cw0, rw0), w10 = O::mul(cw1, rw0);
      const V w01 = O::mul(cw0, rw1), w11 = O::mul(cw1, rw1);
      // e: L and A of taps (i,j) (i,j+1) (i+1,j) (i+1,j+1), TapTable's order.
      const V L = O::add(O::add(O::add(O::mul(w00, e[0]), O::mul(w10, e[4])), O::mul(w01, e[2])), O::mul(w11, e[6]));
      const V A = O::add(O::add(O::add(O::mul(w00, e[1]), O::mul(w10, e[5])), O::mul(w01, e[3])), O::mul(w11, e[7]));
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
      // The 8-bit framebuffer (groups of one span: lane 0 is pixel at[0]):
      // dst = c / 255 and the store's floor(clamp01(v) * 255 + 1/2), lane by
      // lane as float_to_unorm8() and kUnorm8ToFloat do it.
      const size_t pixel = size_t(g.at[0]);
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
      if constexpr (BL != BlendKind::None) out = blend_v<O, BL>(c[k], g.load(plane[k], lanes, full), a, na);
      g.store(plane[k], pass, out, full);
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
