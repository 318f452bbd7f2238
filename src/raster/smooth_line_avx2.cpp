// The AVX2 kernels for smooth lines: coverage, colour parameter, colour and
// depth of eight pixels of a row at a time, either handed back as a row of
// fragments or, for float framebuffers, depth-tested and blended in place.
//
// Every lane performs the scalar operations of coverage(), parameter(),
// line_color() and line_depth() in the same order (mul and add kept apart, no
// FMA; compares and selects exact, NaN handled as the scalar ternaries do),
// so the fragments agree with the reference bit for bit (raster_paths_test).
// The closed form covers pixels between the line's end lines; the few pixels
// an end crosses take the scalar polygon clip, lane by lane. Only the kernel
// carries the avx2 target attribute; it is selected only when the CPU
// reports AVX2.
#if defined(__x86_64__)

#include <immintrin.h>

#include <utility>

#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/line_coverage_p.h"
#include "raster/smooth_line_row_p.h"
#include "raster/tile_raster_p.h"

namespace refsplat::detail {

namespace {

#define AVX2 __attribute__((target("avx2"), always_inline)) inline

AVX2 __m256 select(__m256 mask, __m256 if_true, __m256 if_false) { return _mm256_blendv_ps(if_false, if_true, mask); }

AVX2 __m256 clamp01_v(__m256 v) {
  // v > 0 ? (v < 1 ? v : 1) : 0, NaN -> 0, exactly as clamp01(): vminps
  // returns its second operand unless the first is below it, so min(1, v)
  // is v itself when v is NaN, below 1 or a zero; then max(m, 0) is +0
  // exactly when v is not above 0 (NaN and -0 included).
  return _mm256_max_ps(_mm256_min_ps(_mm256_set1_ps(1.0f), v), _mm256_setzero_ps());
}

// square_cdf()'s per-line constants: everything but c depends on the
// normal alone.
struct CdfConstants {
  float a, b, lo, total, two_ab, half_a;
};

CdfConstants cdf_constants(float nx, float ny) {
  CdfConstants k;
  const float ax = std::fabs(nx), ay = std::fabs(ny);
  k.a = ax < ay ? ax : ay;
  k.b = ax < ay ? ay : ax;
  k.lo = (nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f);
  if (k.a < 1e-6f) k.a = 0.0f;
  k.total = k.a + k.b;
  k.two_ab = 2.0f * k.a * k.b;
  k.half_a = 0.5f * k.a;
  return k;
}

// square_cdf() for eight values of c: every branch computed, then chosen in
// the scalar's order of precedence (the last select wins).
AVX2 __m256 square_cdf_v(const CdfConstants& k, __m256 c) {
  const __m256 a = _mm256_set1_ps(k.a), b = _mm256_set1_ps(k.b), total = _mm256_set1_ps(k.total);
  const __m256 two_ab = _mm256_set1_ps(k.two_ab), one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  const __m256 v = _mm256_sub_ps(c, _mm256_set1_ps(k.lo));
  const __m256 r = _mm256_sub_ps(total, v);
  __m256 res = _mm256_sub_ps(one, _mm256_div_ps(_mm256_mul_ps(r, r), two_ab));
  res = select(_mm256_cmp_ps(v, b, _CMP_LE_OQ), _mm256_div_ps(_mm256_sub_ps(v, _mm256_set1_ps(k.half_a)), b), res);
  res = select(_mm256_cmp_ps(v, a, _CMP_LT_OQ), _mm256_div_ps(_mm256_mul_ps(v, v), two_ab), res);
  res = select(_mm256_cmp_ps(v, total, _CMP_GE_OQ), one, res);
  res = select(_mm256_cmp_ps(v, zero, _CMP_LE_OQ), zero, res);
  return res;
}

AVX2 __m256 lerp_v(float a, float b, __m256 one_minus_t, __m256 t) {
  return _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(a), one_minus_t), _mm256_mul_ps(_mm256_set1_ps(b), t));
}

// One line: its constants, set once; then, row by row, the fragments of
// eight pixels at a time.
struct LineKernel {
  const LineSetup& l;
  int py = 0;
  CdfConstants k;
  __m256 ux, uy, len, hw, neg_hw, x0, ku_min, ku_max, kn_min, kn_max;
  __m256 oy_uy, oy_ux, cy_uy;  // the current row's

  AVX2 explicit LineKernel(const LineSetup& line) : l(line) {
    const SmoothLineGeometry& g = l.geom;
    const float nx = -g.uy, ny = g.ux;
    k = cdf_constants(nx, ny);
    ux = _mm256_set1_ps(g.ux), uy = _mm256_set1_ps(g.uy), len = _mm256_set1_ps(g.len);
    hw = _mm256_set1_ps(g.hw), neg_hw = _mm256_set1_ps(-g.hw), x0 = _mm256_set1_ps(g.x0);
    ku_min = _mm256_set1_ps((g.ux < 0.0f ? g.ux : 0.0f) + (g.uy < 0.0f ? g.uy : 0.0f));
    ku_max = _mm256_set1_ps((g.ux > 0.0f ? g.ux : 0.0f) + (g.uy > 0.0f ? g.uy : 0.0f));
    kn_min = _mm256_set1_ps((nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f));
    kn_max = _mm256_set1_ps((nx > 0.0f ? nx : 0.0f) + (ny > 0.0f ? ny : 0.0f));
  }

  // The y terms of coverage() and parameter() for row `row`.
  AVX2 void set_row(int row) {
    const SmoothLineGeometry& g = l.geom;
    py = row;
    const __m256 oy = _mm256_set1_ps(g.y0 - float(py));
    oy_uy = _mm256_mul_ps(oy, uy), oy_ux = _mm256_mul_ps(oy, ux);
    cy_uy = _mm256_mul_ps(_mm256_set1_ps((float(py) + 0.5f) - g.y0), uy);
  }

  // Pixels x..x+7 (those <= hi): returns the lanes with coverage > 0 as
  // bits, and their colour (alpha times coverage) and depth.
  AVX2 int eight(int x, int hi, __m256 c[4], __m256& z) const {
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
    const __m256i xi = _mm256_add_epi32(_mm256_set1_epi32(x), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    const __m256 px = _mm256_cvtepi32_ps(xi);
    const __m256 valid = _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(hi + 1), xi));
    // coverage(): the start point relative to the pixel, projected on u, n.
    const __m256 ox = _mm256_sub_ps(x0, px);
    const __m256 ou = _mm256_add_ps(_mm256_mul_ps(ox, ux), oy_uy);
    const __m256 on = _mm256_sub_ps(oy_ux, _mm256_mul_ps(ox, uy));
    const __m256 umin = _mm256_sub_ps(ku_min, ou), umax = _mm256_sub_ps(ku_max, ou);
    const __m256 nmin = _mm256_sub_ps(kn_min, on), nmax = _mm256_sub_ps(kn_max, on);
    const __m256 outside = _mm256_or_ps(
        _mm256_or_ps(_mm256_cmp_ps(umax, zero, _CMP_LE_OQ), _mm256_cmp_ps(umin, len, _CMP_GE_OQ)),
        _mm256_or_ps(_mm256_cmp_ps(nmax, neg_hw, _CMP_LE_OQ), _mm256_cmp_ps(nmin, hw, _CMP_GE_OQ)));
    const __m256 between_ends =
        _mm256_and_ps(_mm256_cmp_ps(umin, zero, _CMP_GE_OQ), _mm256_cmp_ps(umax, len, _CMP_LE_OQ));
    __m256 area = _mm256_sub_ps(square_cdf_v(k, _mm256_add_ps(on, hw)), square_cdf_v(k, _mm256_sub_ps(on, hw)));
    area = _mm256_max_ps(area, zero);  // area > 0 ? area : 0
    __m256 cov = select(outside, zero, area);
    // Pixels an end crosses: the scalar polygon clip.
    int clipped = _mm256_movemask_ps(_mm256_andnot_ps(outside, _mm256_andnot_ps(between_ends, valid)));
    if (clipped) {
      alignas(32) float cv[8];
      _mm256_store_ps(cv, cov);
      for (; clipped; clipped &= clipped - 1) {
        const int i = __builtin_ctz(unsigned(clipped));
        cv[i] = coverage(l.geom, x + i, py);
      }
      cov = _mm256_load_ps(cv);
    }
    const int emit = _mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(cov, zero, _CMP_GT_OQ), valid));
    if (!emit) return 0;
    // parameter(), line_color(), line_depth().
    const __m256 cx = _mm256_sub_ps(_mm256_add_ps(px, _mm256_set1_ps(0.5f)), x0);
    __m256 t = _mm256_div_ps(_mm256_add_ps(_mm256_mul_ps(cx, ux), cy_uy), len);
    t = clamp01_v(t);
    const __m256 omt = _mm256_sub_ps(one, t);
    for (int ch = 0; ch < 3; ++ch) c[ch] = clamp01_v(lerp_v(l.c0[ch], l.c1[ch], omt, t));
    c[3] = _mm256_mul_ps(clamp01_v(lerp_v(l.c0[3], l.c1[3], omt, t)), cov);
    z = clamp01_v(lerp_v(l.z0, l.z1, omt, t));
    return emit;
  }
};

__attribute__((target("avx2"))) void smooth_row_avx2(const LineSetup& l, int py, int lo, int hi,
                                                      SmoothRowFragments& out) {
  LineKernel row(l);
  row.set_row(py);
  out.n = 0;
  for (int x = lo; x <= hi; x += 8) {
    __m256 c[4], zv;
    const int emit = row.eight(x, hi, c, zv);
    if (!emit) continue;
    alignas(32) float r[8], g[8], b[8], a[8], z[8];
    _mm256_store_ps(r, c[0]);
    _mm256_store_ps(g, c[1]);
    _mm256_store_ps(b, c[2]);
    _mm256_store_ps(a, c[3]);
    _mm256_store_ps(z, zv);
    for (int m = emit; m; m &= m - 1) {
      const int i = __builtin_ctz(unsigned(m));
      const int j = out.n++;
      out.x[j] = x + i;
      out.r[j] = r[i], out.g[j] = g[i], out.b[j] = b[i], out.a[j] = a[i], out.z[j] = z[i];
    }
  }
}

// Smooth lines into a float framebuffer, depth test and blend eight lanes at
// a time: write_fragment<BL, DP>() per lane (the lanes are distinct pixels).
template <BlendKind BL, DepthKind DP>
__attribute__((target("avx2"))) uint64_t raster_smooth_float_avx2(const LineSetup& l, const PipelineState& st,
                                                                   Framebuffer& fb, const PixelRect& clip) {
  if (l.geom.precise) return raster_line(l, st, fb, clip);  // long lines: double offsets, the reference's
  const PixelRect r = intersect(l.box, clip);
  if (r.empty()) return 0;
  const size_t w = size_t(fb.width());
  float* depth = fb.depth_data();
  float* plane[4] = {fb.plane_f32(0), fb.plane_f32(1), fb.plane_f32(2), fb.plane_f32(3)};
  const __m256 one = _mm256_set1_ps(1.0f);
  uint64_t n = 0;
  LineKernel row(l);
  for (int py = r.y0; py <= r.y1; ++py) {
    int lo, hi;
    if (!smooth_row_span(l, py, r, lo, hi)) continue;
    row.set_row(py);
    for (int x = lo; x <= hi; x += 8) {
      __m256 c[4], z;
      const int emit = row.eight(x, hi, c, z);
      if (!emit) continue;
      n += uint64_t(__builtin_popcount(unsigned(emit)));
      const size_t pixel = size_t(py) * w + size_t(x);
      const __m256i lanes = _mm256_cmpgt_epi32(
          _mm256_and_si256(_mm256_set1_epi32(emit), _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128)), _mm256_setzero_si256());
      __m256 pass = _mm256_castsi256_ps(lanes);
      if constexpr (DP != DepthKind::Off) {
        const __m256 d = _mm256_maskload_ps(depth + pixel, lanes);
        pass = _mm256_and_ps(pass, _mm256_cmp_ps(z, d, _CMP_LT_OQ));
        if (_mm256_movemask_ps(pass) == 0) continue;
        if constexpr (DP == DepthKind::LessWrite) _mm256_maskstore_ps(depth + pixel, _mm256_castps_si256(pass), z);
      }
      const __m256i store = _mm256_castps_si256(pass);
      if constexpr (BL == BlendKind::None) {
        for (int ch = 0; ch < 4; ++ch) _mm256_maskstore_ps(plane[ch] + pixel, store, c[ch]);
      } else {
        const __m256 a = c[3], na = _mm256_sub_ps(one, c[3]);
        for (int ch = 0; ch < 4; ++ch) {
          const __m256 d = _mm256_maskload_ps(plane[ch] + pixel, store);
          __m256 out;
          if constexpr (BL == BlendKind::Over) out = _mm256_add_ps(_mm256_mul_ps(c[ch], a), _mm256_mul_ps(d, na));
          if constexpr (BL == BlendKind::PremultipliedOver)
            out = _mm256_add_ps(_mm256_mul_ps(c[ch], one), _mm256_mul_ps(d, na));
          if constexpr (BL == BlendKind::Add) out = _mm256_add_ps(_mm256_mul_ps(c[ch], one), _mm256_mul_ps(d, one));
          if constexpr (BL == BlendKind::Absorb)
            out = _mm256_add_ps(_mm256_mul_ps(c[ch], _mm256_setzero_ps()), _mm256_mul_ps(d, na));
          _mm256_maskstore_ps(plane[ch] + pixel, store, out);
        }
      }
    }
  }
  return n;
}

// Smooth lines into an 8-bit framebuffer: the row kernel's fragments
// through write_fragment<BL, DP>().
template <BlendKind BL, DepthKind DP>
uint64_t raster_smooth_rows_avx2(const LineSetup& l, const PipelineState& st, Framebuffer& fb, const PixelRect& clip) {
  if (l.geom.precise) return raster_line(l, st, fb, clip);  // long lines: double offsets, the reference's
  const PixelRect r = intersect(l.box, clip);
  if (r.empty()) return 0;
  return raster_smooth_line_rows(l, r, &smooth_row_avx2,
                                 [&](int x, int y, const float c[4], float z) { write_fragment<BL, DP>(fb, x, y, c, z); });
}

// Aliased lines have no SIMD kernel (select_kernels() takes the scalar tier).
template <size_t I>
constexpr LineRasterFn entry() {
  if constexpr (!line_key_smooth(I))
    return nullptr;
  else if constexpr (line_key_u8(I))
    return &raster_smooth_rows_avx2<line_key_blend(I), line_key_depth(I)>;
  else
    return &raster_smooth_float_avx2<line_key_blend(I), line_key_depth(I)>;
}

template <size_t... I>
constexpr LineKernels make_table(std::index_sequence<I...>) {
  return {entry<I>()...};
}

}  // namespace

constinit const LineKernels kSimdLineKernels = make_table(std::make_index_sequence<kLineKeys>{});

}  // namespace refsplat::detail

#else  // not x86-64: no AVX2 kernels; every entry empty, so the scalar tier draws (the same bytes)

#include "raster/fast_paths_p.h"

namespace refsplat::detail {

constinit const LineKernels kSimdLineKernels{};

}  // namespace refsplat::detail

#endif
