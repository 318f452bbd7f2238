// The AVX2 row kernel for smooth lines: coverage, colour parameter, colour
// and depth of eight pixels of a row at a time.
//
// Every lane performs the scalar operations of coverage(), parameter(),
// line_color() and line_depth() in the same order (mul and add kept apart, no
// FMA; compares and selects exact, NaN handled as the scalar ternaries do),
// so the fragments agree with the reference bit for bit (raster_paths_test).
// The closed form covers pixels between the line's end lines; the few pixels
// an end crosses take the scalar polygon clip, lane by lane. Only the kernel
// carries the avx2 target attribute; it is selected only when the CPU
// reports AVX2.
#include <immintrin.h>

#include "raster/line_coverage_p.h"
#include "raster/smooth_line_row_p.h"

namespace refsplat::detail {

namespace {

#define AVX2 __attribute__((target("avx2"), always_inline)) inline

AVX2 __m256 select(__m256 mask, __m256 if_true, __m256 if_false) { return _mm256_blendv_ps(if_false, if_true, mask); }

AVX2 __m256 clamp01_v(__m256 v) {
  // v > 0 ? (v < 1 ? v : 1) : 0, NaN -> 0, exactly as clamp01().
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  return select(_mm256_cmp_ps(v, zero, _CMP_GT_OQ), select(_mm256_cmp_ps(v, one, _CMP_LT_OQ), v, one), zero);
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

__attribute__((target("avx2"))) void smooth_row_avx2(const LineSetup& l, int py, int lo, int hi,
                                                      SmoothRowFragments& out) {
  const SmoothLineGeometry& g = l.geom;
  const float nx = -g.uy, ny = g.ux;
  const CdfConstants k = cdf_constants(nx, ny);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const __m256 ux = _mm256_set1_ps(g.ux), uy = _mm256_set1_ps(g.uy), len = _mm256_set1_ps(g.len);
  const __m256 hw = _mm256_set1_ps(g.hw), neg_hw = _mm256_set1_ps(-g.hw);
  const __m256 x0 = _mm256_set1_ps(g.x0);
  // Row constants: the y terms of coverage() and parameter().
  const __m256 oy = _mm256_set1_ps(g.y0 - float(py));
  const __m256 oy_uy = _mm256_mul_ps(oy, uy), oy_ux = _mm256_mul_ps(oy, ux);
  const __m256 cy_uy = _mm256_mul_ps(_mm256_set1_ps((float(py) + 0.5f) - g.y0), uy);
  const __m256 ku_min = _mm256_set1_ps((g.ux < 0.0f ? g.ux : 0.0f) + (g.uy < 0.0f ? g.uy : 0.0f));
  const __m256 ku_max = _mm256_set1_ps((g.ux > 0.0f ? g.ux : 0.0f) + (g.uy > 0.0f ? g.uy : 0.0f));
  const __m256 kn_min = _mm256_set1_ps((nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f));
  const __m256 kn_max = _mm256_set1_ps((nx > 0.0f ? nx : 0.0f) + (ny > 0.0f ? ny : 0.0f));
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  out.n = 0;
  for (int x = lo; x <= hi; x += 8) {
    const __m256i xi = _mm256_add_epi32(_mm256_set1_epi32(x), lane);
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
    area = select(_mm256_cmp_ps(area, zero, _CMP_GT_OQ), area, zero);
    __m256 cov = select(outside, zero, area);
    // Pixels an end crosses: the scalar polygon clip.
    int clipped = _mm256_movemask_ps(_mm256_andnot_ps(outside, _mm256_andnot_ps(between_ends, valid)));
    if (clipped) {
      alignas(32) float c[8];
      _mm256_store_ps(c, cov);
      for (; clipped; clipped &= clipped - 1) {
        const int i = __builtin_ctz(unsigned(clipped));
        c[i] = coverage(g, x + i, py);
      }
      cov = _mm256_load_ps(c);
    }
    const int emit = _mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(cov, zero, _CMP_GT_OQ), valid));
    if (!emit) continue;
    // parameter(), line_color(), line_depth().
    const __m256 cx = _mm256_sub_ps(_mm256_add_ps(px, _mm256_set1_ps(0.5f)), x0);
    __m256 t = _mm256_div_ps(_mm256_add_ps(_mm256_mul_ps(cx, ux), cy_uy), len);
    t = select(_mm256_cmp_ps(t, zero, _CMP_GT_OQ), select(_mm256_cmp_ps(t, one, _CMP_LT_OQ), t, one), zero);
    const __m256 omt = _mm256_sub_ps(one, t);
    alignas(32) float r[8], gg[8], b[8], a[8], z[8];
    _mm256_store_ps(r, clamp01_v(lerp_v(l.c0[0], l.c1[0], omt, t)));
    _mm256_store_ps(gg, clamp01_v(lerp_v(l.c0[1], l.c1[1], omt, t)));
    _mm256_store_ps(b, clamp01_v(lerp_v(l.c0[2], l.c1[2], omt, t)));
    _mm256_store_ps(a, _mm256_mul_ps(clamp01_v(lerp_v(l.c0[3], l.c1[3], omt, t)), cov));
    _mm256_store_ps(z, clamp01_v(lerp_v(l.z0, l.z1, omt, t)));
    for (int m = emit; m; m &= m - 1) {
      const int i = __builtin_ctz(unsigned(m));
      const int j = out.n++;
      out.x[j] = x + i;
      out.r[j] = r[i], out.g[j] = gg[i], out.b[j] = b[i], out.a[j] = a[i], out.z[j] = z[i];
    }
  }
}

}  // namespace

SmoothRowFn select_avx2_smooth_row() {
  static const bool cpu_has_avx2 = __builtin_cpu_supports("avx2");
  return cpu_has_avx2 ? &smooth_row_avx2 : nullptr;
}

}  // namespace refsplat::detail
