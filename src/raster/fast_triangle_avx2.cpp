// AVX2 span kernels for the splatting states: eight pixels of a row at a
// time, LUMINANCE_ALPHA textures (the footprint and icon textures) under
// BLEND or MODULATE, or untextured; over, premultiplied over, additive or no
// blending; depth off, or LESS with or without depth writes; float or 8-bit
// framebuffer.
//
// Every lane performs the scalar reference's operations in the same order
// (mul and add kept separate, no FMA; floor, compares and selects exact), so
// the kernels agree with the reference bit for bit (raster_paths_test). Only
// the kernels carry the avx2 target attribute, so nothing compiled here can
// leak AVX2 code into callers on other CPUs; they are selected only when the
// CPU reports AVX2.
//
// Texels come from the bilinear tap table: one 32-byte load per pixel (the 8
// values of its 2x2 LA taps), transposed 8x8 into one register per tap and
// channel. Gathers measured slower here (PERF-NOTES).
#if defined(__x86_64__)

#include <immintrin.h>

#include <utility>

#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/texture_sample_p.h"
#include "raster/texture_taps_p.h"
#include "raster/tile_raster_p.h"

namespace refsplat::detail {

namespace {

enum class Tex { None, LA_Blend, LA_Modulate };
using Blend = BlendKind;
using Depth = DepthKind;

#define AVX2 __attribute__((target("avx2"), always_inline)) inline

AVX2 __m256 clamp01_v(__m256 v) {
  // v > 0 ? (v < 1 ? v : 1) : 0, NaN -> 0, exactly as clamp01().
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  const __m256 hi = _mm256_blendv_ps(one, v, _mm256_cmp_ps(v, one, _CMP_LT_OQ));
  return _mm256_blendv_ps(zero, hi, _mm256_cmp_ps(v, zero, _CMP_GT_OQ));
}

AVX2 __m256 plane_v(const Plane& p, __m256 X, __m256 Y) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(p.c), _mm256_mul_ps(_mm256_set1_ps(p.dx), X)),
                       _mm256_mul_ps(_mm256_set1_ps(p.dy), Y));
}

// wrap_coordinate() for eight lanes.
AVX2 __m256 wrap_coordinate_v(__m256 s, TexWrap wrap, int n) {
  const __m256 absmask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 finite = _mm256_cmp_ps(_mm256_and_ps(s, absmask), _mm256_set1_ps(3.0e38f), _CMP_LE_OQ);
  s = _mm256_blendv_ps(_mm256_setzero_ps(), s, finite);
  switch (wrap) {
    case TexWrap::Repeat:
      return _mm256_sub_ps(s, _mm256_floor_ps(s));
    case TexWrap::Clamp: {
      const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
      const __m256 hi = _mm256_blendv_ps(s, one, _mm256_cmp_ps(s, one, _CMP_GT_OQ));
      return _mm256_blendv_ps(hi, zero, _mm256_cmp_ps(s, zero, _CMP_LT_OQ));
    }
    case TexWrap::ClampToEdge: {
      const float lo_s = 1.0f / float(2 * n);
      const __m256 lo = _mm256_set1_ps(lo_s), hi = _mm256_set1_ps(1.0f - lo_s);
      const __m256 h = _mm256_blendv_ps(s, hi, _mm256_cmp_ps(s, hi, _CMP_GT_OQ));
      return _mm256_blendv_ps(h, lo, _mm256_cmp_ps(s, lo, _CMP_LT_OQ));
    }
  }
  return s;
}

// linear_axis_raw() for eight lanes.
AVX2 void linear_axis_v(__m256 s, TexWrap wrap, int n, __m256i& raw, __m256& alpha) {
  const __m256 u = _mm256_mul_ps(wrap_coordinate_v(s, wrap, n), _mm256_set1_ps(float(n)));
  const __m256 a = _mm256_sub_ps(u, _mm256_set1_ps(0.5f));
  const __m256 fl = _mm256_floor_ps(a);
  alpha = _mm256_sub_ps(a, fl);
  raw = _mm256_cvttps_epi32(fl);
}

AVX2 void transpose8(__m256 r[8]) {
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  const __m256 t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
  const __m256 t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
  const __m256 s0 = _mm256_shuffle_ps(t0, t2, 0x44), s1 = _mm256_shuffle_ps(t0, t2, 0xee);
  const __m256 s2 = _mm256_shuffle_ps(t1, t3, 0x44), s3 = _mm256_shuffle_ps(t1, t3, 0xee);
  const __m256 s4 = _mm256_shuffle_ps(t4, t6, 0x44), s5 = _mm256_shuffle_ps(t4, t6, 0xee);
  const __m256 s6 = _mm256_shuffle_ps(t5, t7, 0x44), s7 = _mm256_shuffle_ps(t5, t7, 0xee);
  r[0] = _mm256_permute2f128_ps(s0, s4, 0x20);
  r[1] = _mm256_permute2f128_ps(s1, s5, 0x20);
  r[2] = _mm256_permute2f128_ps(s2, s6, 0x20);
  r[3] = _mm256_permute2f128_ps(s3, s7, 0x20);
  r[4] = _mm256_permute2f128_ps(s0, s4, 0x31);
  r[5] = _mm256_permute2f128_ps(s1, s5, 0x31);
  r[6] = _mm256_permute2f128_ps(s2, s6, 0x31);
  r[7] = _mm256_permute2f128_ps(s3, s7, 0x31);
}

constexpr int kMaxTile = kMaxTileSize;  // a clip rectangle is at most one tile wide

template <Tex TX, Blend BL, Depth DP, bool U8>
__attribute__((target("avx2"))) uint64_t raster_avx2(const TriangleSetup& t, const PipelineState& st,
                                                     const Texture* tex, const TapTable* taps, Framebuffer& fb,
                                                     const PixelRect& clip) {
  constexpr bool kTextured = TX != Tex::None;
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

  // Aligned textures: the column taps once per column (padded to whole groups).
  alignas(32) int col_off[kMaxTile + 8];
  alignas(32) float col_w0[kMaxTile + 8], col_w1[kMaxTile + 8];
  if (aligned) {
    for (int px = r.x0; px <= r.x1 + 7; ++px) {
      const float X = (float(px) + 0.5f) - t.x0;
      int raw;
      float alpha;
      linear_axis_raw(t.s.at(X, 0.0f), st.wrap_s, tw, raw, alpha);
      col_off[px - r.x0] = (raw + 1) * stride;
      col_w1[px - r.x0] = alpha;
      col_w0[px - r.x0] = 1.0f - alpha;
    }
  }

  const __m256 iota = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i iota_i = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  __m256 cconst[4];
  for (int k = 0; k < 4; ++k) cconst[k] = _mm256_set1_ps(clamp01(t.color[k].c));
  __m256 env[3];
  for (int k = 0; k < 3; ++k) env[k] = _mm256_set1_ps(st.env_color[k]);
  const __m256 one = _mm256_set1_ps(1.0f);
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
    const __m256 Y = _mm256_set1_ps(Ys);
    int row_base = 0;
    __m256 rw0 = one, rw1 = one;
    if (aligned) {
      int raw;
      float beta;
      linear_axis_raw(t.t.at(0.0f, Ys), st.wrap_t, th, raw, beta);
      row_base = (raw + 1) * row_entries * stride;
      rw1 = _mm256_set1_ps(beta);
      rw0 = _mm256_set1_ps(1.0f - beta);
    }
    for (int sp = 0; sp < spans; ++sp) {
      const int lo = los[sp], hi = his[sp];
      for (int px = lo; px <= hi; px += 8) {
        const int valid = hi - px + 1 < 8 ? hi - px + 1 : 8;
        const __m256i lanes = _mm256_cmpgt_epi32(_mm256_set1_epi32(valid), iota_i);
        const size_t pixel = size_t(py) * w + size_t(px);
        const __m256 X = _mm256_sub_ps(
            _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(float(px)), iota), _mm256_set1_ps(0.5f)), _mm256_set1_ps(t.x0));
        n += uint64_t(valid);
        __m256 pass = _mm256_castsi256_ps(lanes);
        if constexpr (DP != Depth::Off) {
          const __m256 z = clamp01_v(plane_v(t.z, X, Y));
          const __m256 d = valid == 8 ? _mm256_loadu_ps(depth + pixel) : _mm256_maskload_ps(depth + pixel, lanes);
          pass = _mm256_and_ps(pass, _mm256_cmp_ps(z, d, _CMP_LT_OQ));
          if (_mm256_movemask_ps(pass) == 0) continue;
          if constexpr (DP == Depth::LessWrite) _mm256_maskstore_ps(depth + pixel, _mm256_castps_si256(pass), z);
        }
        __m256 c[4];
        if (constant_color) {
          for (int k = 0; k < 4; ++k) c[k] = cconst[k];
        } else {
          const __m256 wq = perspective ? _mm256_div_ps(one, plane_v(t.q, X, Y)) : one;
          for (int k = 0; k < 4; ++k)
            c[k] = clamp01_v(t.color_perspective ? _mm256_mul_ps(plane_v(t.color[k], X, Y), wq)
                                                 : plane_v(t.color[k], X, Y));
        }
        if constexpr (kTextured) {
          alignas(32) int off[8];
          __m256 cw0, cw1;
          if (aligned) {
            const __m256i co = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(col_off + (px - r.x0)));
            _mm256_store_si256(reinterpret_cast<__m256i*>(off), _mm256_add_epi32(co, _mm256_set1_epi32(row_base)));
            cw0 = _mm256_loadu_ps(col_w0 + (px - r.x0));
            cw1 = _mm256_loadu_ps(col_w1 + (px - r.x0));
          } else {
            __m256 s = plane_v(t.s, X, Y), tt = plane_v(t.t, X, Y);
            if (t.tex_perspective) {
              const __m256 wq = _mm256_div_ps(one, plane_v(t.q, X, Y));
              s = _mm256_mul_ps(s, wq);
              tt = _mm256_mul_ps(tt, wq);
            }
            __m256i si, ti;
            __m256 a, b;
            linear_axis_v(s, st.wrap_s, tw, si, a);
            linear_axis_v(tt, st.wrap_t, th, ti, b);
            cw1 = a;
            cw0 = _mm256_sub_ps(one, a);
            rw1 = b;
            rw0 = _mm256_sub_ps(one, b);
            const __m256i one_i = _mm256_set1_epi32(1);
            const __m256i entry =
                _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(ti, one_i), _mm256_set1_epi32(row_entries)),
                                 _mm256_add_epi32(si, one_i));
            _mm256_store_si256(reinterpret_cast<__m256i*>(off), _mm256_mullo_epi32(entry, _mm256_set1_epi32(stride)));
          }
          __m256 e[8];
          for (int k = 0; k < 8; ++k) e[k] = _mm256_loadu_ps(tap_data + off[k < valid ? k : 0]);
          transpose8(e);  // e[0..7] = t00L t00A t10L t10A t01L t01A t11L t11A
          const __m256 w00 = _mm256_mul_ps(cw0, rw0), w10 = _mm256_mul_ps(cw1, rw0);
          const __m256 w01 = _mm256_mul_ps(cw0, rw1), w11 = _mm256_mul_ps(cw1, rw1);
          const __m256 L =
              _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(w00, e[0]), _mm256_mul_ps(w10, e[2])),
                                          _mm256_mul_ps(w01, e[4])),
                            _mm256_mul_ps(w11, e[6]));
          const __m256 A =
              _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(w00, e[1]), _mm256_mul_ps(w10, e[3])),
                                          _mm256_mul_ps(w01, e[5])),
                            _mm256_mul_ps(w11, e[7]));
          if constexpr (TX == Tex::LA_Blend) {
            const __m256 nl = _mm256_sub_ps(one, L);
            for (int k = 0; k < 3; ++k) c[k] = _mm256_add_ps(_mm256_mul_ps(c[k], nl), _mm256_mul_ps(env[k], L));
          } else {
            for (int k = 0; k < 3; ++k) c[k] = _mm256_mul_ps(c[k], L);
          }
          c[3] = _mm256_mul_ps(c[3], A);
        }
        if constexpr (U8) {
          // The 8-bit framebuffer: dst = c / 255 and the store's
          // floor(clamp01(v) * 255 + 1/2), lane by lane as float_to_unorm8()
          // and kUnorm8ToFloat do it; the bytes move one lane at a time.
          alignas(32) int flags[8], bytes[8];
          _mm256_store_si256(reinterpret_cast<__m256i*>(flags), _mm256_castps_si256(pass));
          const __m256 a = c[3], na = _mm256_sub_ps(one, c[3]);
          for (int k = 0; k < 4; ++k) {
            uint8_t* p8 = plane8[k] + pixel;
            __m256 out = c[k];
            __m256i old8 = _mm256_setzero_si256();
            if (valid == 8) {
              // A whole group inside the span: eight bytes at once.
              old8 = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p8)));
            } else {
              alignas(32) int dst[8] = {0, 0, 0, 0, 0, 0, 0, 0};
              for (int l = 0; l < valid; ++l) dst[l] = p8[l];
              old8 = _mm256_load_si256(reinterpret_cast<const __m256i*>(dst));
            }
            if constexpr (BL != Blend::None) {
              const __m256 d = _mm256_div_ps(_mm256_cvtepi32_ps(old8), _mm256_set1_ps(255.0f));
              if constexpr (BL == Blend::Over) out = _mm256_add_ps(_mm256_mul_ps(c[k], a), _mm256_mul_ps(d, na));
              if constexpr (BL == Blend::PremultipliedOver)
                out = _mm256_add_ps(_mm256_mul_ps(c[k], one), _mm256_mul_ps(d, na));
              if constexpr (BL == Blend::Add) out = _mm256_add_ps(_mm256_mul_ps(c[k], one), _mm256_mul_ps(d, one));
              if constexpr (BL == Blend::Absorb)
                out = _mm256_add_ps(_mm256_mul_ps(c[k], _mm256_setzero_ps()), _mm256_mul_ps(d, na));
            }
            const __m256 q = _mm256_add_ps(_mm256_mul_ps(clamp01_v(out), _mm256_set1_ps(255.0f)), _mm256_set1_ps(0.5f));
            const __m256i result = _mm256_cvttps_epi32(q);
            if (valid == 8) {
              // Failing lanes keep their old bytes; all eight pixels belong to
              // this span, so writing them back is safe.
              const __m256i merged = _mm256_blendv_epi8(old8, result, _mm256_castps_si256(pass));
              const __m128i lo = _mm256_castsi256_si128(merged), hi = _mm256_extracti128_si256(merged, 1);
              const __m128i w16 = _mm_packus_epi32(lo, hi);
              _mm_storel_epi64(reinterpret_cast<__m128i*>(p8), _mm_packus_epi16(w16, w16));
            } else {
              _mm256_store_si256(reinterpret_cast<__m256i*>(bytes), result);
              for (int l = 0; l < valid; ++l)
                if (flags[l]) p8[l] = uint8_t(bytes[l]);
            }
          }
          continue;
        }
        // Whole groups where every lane passes use plain loads and stores.
        const __m256i store_mask = _mm256_castps_si256(pass);
        const bool full = _mm256_movemask_ps(pass) == 0xff;
        if constexpr (BL == Blend::None) {
          for (int k = 0; k < 4; ++k) {
            if (full)
              _mm256_storeu_ps(plane[k] + pixel, c[k]);
            else
              _mm256_maskstore_ps(plane[k] + pixel, store_mask, c[k]);
          }
        } else {
          const __m256 a = c[3], na = _mm256_sub_ps(one, c[3]);
          for (int k = 0; k < 4; ++k) {
            const __m256 d = full ? _mm256_loadu_ps(plane[k] + pixel) : _mm256_maskload_ps(plane[k] + pixel, lanes);
            __m256 out;
            if constexpr (BL == Blend::Over) out = _mm256_add_ps(_mm256_mul_ps(c[k], a), _mm256_mul_ps(d, na));
            if constexpr (BL == Blend::PremultipliedOver)
              out = _mm256_add_ps(_mm256_mul_ps(c[k], one), _mm256_mul_ps(d, na));
            if constexpr (BL == Blend::Add) out = _mm256_add_ps(_mm256_mul_ps(c[k], one), _mm256_mul_ps(d, one));
            if constexpr (BL == Blend::Absorb)
              out = _mm256_add_ps(_mm256_mul_ps(c[k], _mm256_setzero_ps()), _mm256_mul_ps(d, na));
            if (full)
              _mm256_storeu_ps(plane[k] + pixel, out);
            else
              _mm256_maskstore_ps(plane[k] + pixel, store_mask, out);
          }
        }
      }
    }
  }
  return n;
}

#undef AVX2

// The kernels cover untextured and LUMINANCE_ALPHA classes; the others
// have no SIMD entry (select_kernels() then takes the scalar tier).
constexpr Tex simd_tex(TexKind k) {
  return k == TexKind::None ? Tex::None : k == TexKind::LA_Blend ? Tex::LA_Blend : Tex::LA_Modulate;
}
constexpr bool covered(TexKind k) {
  return k == TexKind::None || k == TexKind::LA_Blend || k == TexKind::LA_Modulate;
}

template <size_t I>
constexpr TriangleRasterFn entry() {
  if constexpr (covered(triangle_key_tex(I)))
    return &raster_avx2<simd_tex(triangle_key_tex(I)), triangle_key_blend(I), triangle_key_depth(I), triangle_key_u8(I)>;
  else
    return nullptr;
}

template <size_t... I>
constexpr TriangleKernels make_table(std::index_sequence<I...>) {
  return {entry<I>()...};
}

}  // namespace

constinit const TriangleKernels kSimdTriangleKernels = make_table(std::make_index_sequence<kTriangleKeys>{});

}  // namespace refsplat::detail

#else  // not x86-64: no AVX2 kernels; every entry empty, so the scalar tier draws (the same bytes)

#include "raster/fast_paths_p.h"

namespace refsplat::detail {

constinit const TriangleKernels kSimdTriangleKernels{};

}  // namespace refsplat::detail

#endif
