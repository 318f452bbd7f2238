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
//   set1 seti iota add sub mul div floor abs cvtt cvt iadd imul store_i
//   lt gt le select(m, a, b) = m ? a : b, both none all first(valid)
//   load(p, m, full) store(p, m, v, full)  (full: every lane, unmasked)
//   load_taps(data, off, valid, e)  e[0..7] = t00L t00A t10L t10A t01L t01A t11L t11A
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
[[gnu::always_inline]] inline typename O::V clamp01_v(typename O::V v) {
  // v > 0 ? (v < 1 ? v : 1) : 0, NaN -> 0, exactly as clamp01().
  const auto one = O::set1(1.0f), zero = O::set1(0.0f);
  return O::select(O::gt(v, zero), O::select(O::lt(v, one), v, one), zero);
}

template <class O>
[[gnu::always_inline]] inline typename O::V plane_v(const Plane& p, typename O::V X, typename O::V Y) {
  return O::add(O::add(O::set1(p.c), O::mul(O::set1(p.dx), X)), O::mul(O::set1(p.dy), Y));
}

// wrap_coordinate() for a group of lanes.
template <class O>
[[gnu::always_inline]] inline typename O::V wrap_coordinate_v(typename O::V s, TexWrap wrap, int n) {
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
[[gnu::always_inline]] inline void linear_axis_v(typename O::V s, TexWrap wrap, int n, typename O::I& raw,
                                                 typename O::V& alpha) {
  const auto u = O::mul(wrap_coordinate_v<O>(s, wrap, n), O::set1(float(n)));
  const auto a = O::sub(u, O::set1(0.5f));
  const auto fl = O::floor(a);
  alpha = O::sub(a, fl);
  raw = O::cvtt(fl);
}

template <class O, BlendKind BL>
[[gnu::always_inline]] inline typename O::V blend_v(typename O::V c, typename O::V d, typename O::V a,
                                                    typename O::V na) {
  const auto one = O::set1(1.0f);
  if constexpr (BL == BlendKind::Over) return O::add(O::mul(c, a), O::mul(d, na));
  if constexpr (BL == BlendKind::PremultipliedOver) return O::add(O::mul(c, one), O::mul(d, na));
  if constexpr (BL == BlendKind::Add) return O::add(O::mul(c, one), O::mul(d, one));
  if constexpr (BL == BlendKind::Absorb) return O::add(O::mul(c, O::set1(0.0f)), O::mul(d, na));
  return c;
}

template <class O, SimdTex TX, BlendKind BL, DepthKind DP, bool U8>
uint64_t raster_simd(const TriangleSetup& t, const PipelineState& st, const Texture* tex, const TapTable* taps,
                     Framebuffer& fb, const PixelRect& clip) {
  using V = typename O::V;
  using I = typename O::I;
  using M = typename O::M;
  constexpr int W = O::W;
  constexpr bool kTextured = TX != SimdTex::None;
  // The kernels cover LINEAR filtering only; NEAREST triangles, and those
  // whose fragments choose their filter, take the reference.
  if (kTextured && (t.filter != TexFilter::Linear || t.filter_per_fragment))
    return raster_triangle_reference(t, st, tex, fb, clip);
  const PixelRect r = intersect(t.box, clip);
  if (r.empty()) return 0;

  const bool perspective = t.color_perspective || t.tex_perspective;
  bool constant_color = !t.color_perspective;
  for (int k = 0; k < 4; ++k) constant_color = constant_color && t.color[k].dx == 0 && t.color[k].dy == 0;
  const bool aligned = kTextured && !t.tex_perspective && t.s.dy == 0 && t.t.dx == 0;
  const int tw = kTextured ? tex->width() : 1, th = kTextured ? tex->height() : 1;
  const int stride = kTextured ? taps->stride : 0;  // 8 floats for LA
  const int row_entries = tw + 1;

  // Aligned textures: the column taps once per column (padded to whole
  // groups; a clip rectangle is at most one tile wide).
  alignas(64) int col_off[kMaxTileSize + W];
  alignas(64) float col_w0[kMaxTileSize + W], col_w1[kMaxTileSize + W];
  if (aligned) {
    for (int px = r.x0; px <= r.x1 + W - 1; ++px) {
      const float X = (float(px) + 0.5f) - t.x0;
      int raw;
      float alpha;
      linear_axis_raw(t.s.at(X, 0.0f), st.wrap_s, tw, raw, alpha);
      col_off[px - r.x0] = (raw + 1) * stride;
      col_w1[px - r.x0] = alpha;
      col_w0[px - r.x0] = 1.0f - alpha;
    }
  }

  const V iota = O::iota(), one = O::set1(1.0f);
  V cconst[4];
  for (int k = 0; k < 4; ++k) cconst[k] = O::set1(clamp01(t.color[k].c));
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
    int los[2], his[2];
    const int spans = triangle_row_spans(t, py, r.x0, r.x1, los, his);
    if (spans == 0) continue;
    const float Ys = (float(py) + 0.5f) - t.y0;
    const V Y = O::set1(Ys);
    int row_base = 0;
    V rw0 = one, rw1 = one;
    if (aligned) {
      int raw;
      float beta;
      linear_axis_raw(t.t.at(0.0f, Ys), st.wrap_t, th, raw, beta);
      row_base = (raw + 1) * row_entries * stride;
      rw1 = O::set1(beta);
      rw0 = O::set1(1.0f - beta);
    }
    for (int sp = 0; sp < spans; ++sp) {
      const int lo = los[sp], hi = his[sp];
      for (int px = lo; px <= hi; px += W) {
        const int valid = hi - px + 1 < W ? hi - px + 1 : W;
        const bool whole = valid == W;
        const M lanes = O::first(valid);
        const size_t pixel = size_t(py) * w + size_t(px);
        const V X = O::sub(O::add(O::add(O::set1(float(px)), iota), O::set1(0.5f)), O::set1(t.x0));
        n += uint64_t(valid);
        M pass = lanes;
        if constexpr (DP != DepthKind::Off) {
          const V z = clamp01_v<O>(plane_v<O>(t.z, X, Y));
          const V d = O::load(depth + pixel, lanes, whole);
          pass = O::both(pass, O::lt(z, d));
          if (O::none(pass)) continue;
          if constexpr (DP == DepthKind::LessWrite) O::store(depth + pixel, pass, z, O::all(pass));
        }
        V c[4];
        if (constant_color) {
          for (int k = 0; k < 4; ++k) c[k] = cconst[k];
        } else {
          const V wq = perspective ? O::div(one, plane_v<O>(t.q, X, Y)) : one;
          for (int k = 0; k < 4; ++k)
            c[k] = clamp01_v<O>(t.color_perspective ? O::mul(plane_v<O>(t.color[k], X, Y), wq)
                                                    : plane_v<O>(t.color[k], X, Y));
        }
        if constexpr (kTextured) {
          // Each lane's tap entry: base + off[lane]. Aligned textures read
          // the column table as it is (a vector store of offsets reloaded
          // lane by lane would wait on store forwarding at every group).
          alignas(64) int off_table[W];
          const float* base = tap_data;
          const int* off = off_table;
          V cw0, cw1;
          if (aligned) {
            base = tap_data + row_base;
            off = col_off + (px - r.x0);
            cw0 = O::load(col_w0 + (px - r.x0), lanes, true);
            cw1 = O::load(col_w1 + (px - r.x0), lanes, true);
          } else {
            V s = plane_v<O>(t.s, X, Y), tt = plane_v<O>(t.t, X, Y);
            if (t.tex_perspective) {
              const V wq = O::div(one, plane_v<O>(t.q, X, Y));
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
            O::store_i(off_table, O::imul(entry, O::seti(stride)));
          }
          V e[8];
          O::load_taps(base, off, valid, e);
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

template <class O, size_t... I>
constexpr TriangleKernels make_simd_table(std::index_sequence<I...>) {
  return {simd_entry<O, I>()...};
}

}  // namespace
}  // namespace refsplat::detail
