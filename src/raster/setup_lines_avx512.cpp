// The wide tier's smooth-line set-up: eight lines at a time, a lane each
// (AVX-512 F, DQ, VL; no FMA).
//
// A smooth line's set-up is a chain: the length's double square root, the
// direction's two double divisions, the rectangle's corners from them and
// four float divisions for its edges' slopes. One line at a time, that
// chain was the set-up's cost: setting every line up a second time, into a
// set-up that stayed in cache, added 85-105 ms to a one-thread line-bundle
// frame of 670 ms (3.2 M lines). In lanes, eight chains share each step.
//
// Every lane performs setup_line_body()'s and make_smooth_line_geometry()'s
// operations on its line in the same order (setup_body_p.h,
// line_coverage.cpp): the same float and double sums, products, quotients,
// square root and roundings, std::min, max and floor as the same compares,
// selects and roundings. So the set-ups are the scalar copy's bit for bit
// (SetupCopies.LinesInLanesAreTheScalarSetUps). Aliased lines take the
// scalar copy. As in the other wide files, every header is included before
// the target region opens, and what is inside has internal linkage but the
// entry.
#include <cstdint>
#include <limits>

#include "raster/line_coverage.h"
#include "raster/setup_functions_p.h"
#include "raster/setup_p.h"
#include "raster/simd_target_p.h"

#if defined(__x86_64__)

#include "raster/avx512_p.h"

REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)

#include "raster/setup_lanes_avx512_p.h"

namespace refsplat::detail {

namespace {

using I = __m256i;  // eight int32

F fadd(F a, F b) { return _mm256_add_ps(a, b); }
F fsub(F a, F b) { return _mm256_sub_ps(a, b); }
F fmul(F a, F b) { return _mm256_mul_ps(a, b); }

// int(std::floor(v)) + add.
I floor_plus(F v, int add) {
  return _mm256_add_epi32(_mm256_cvttps_epi32(_mm256_floor_ps(v)), _mm256_set1_epi32(add));
}

// The lanes' values, stored lane by lane into their set-ups.
struct LaneValues {
  alignas(32) float dx[8], dy[8], len2[8], ux[8], uy[8], len[8], hw[8];
  alignas(32) float corner_x[4][8], corner_y[4][8], slope[4][8];
  alignas(32) float c0[4][8], c1[4][8];
  alignas(32) int box[4][8];
  alignas(64) double ux_d[8], uy_d[8], len_d[8];
};

}  // namespace

unsigned setup_lines_wide(const LineInput* in, int n, int fb_width, int fb_height, LineSetup* const* out) {
  // The ends' values by lane; lanes past n repeat lane 0.
  alignas(32) float ax[8], ay[8], az[8], bx[8], by[8], bz[8], ca[4][8], cb[4][8], width[8];
  M scalar = 0, flat = 0;
  for (int k = 0; k < 8; ++k) {
    const LineInput& l = in[k < n ? k : 0];
    const LineVertex &a = l.ends[0], &b = l.ends[1];
    ax[k] = a.x, ay[k] = a.y, az[k] = a.z, bx[k] = b.x, by[k] = b.y, bz[k] = b.z;
    ca[0][k] = a.r, ca[1][k] = a.g, ca[2][k] = a.b, ca[3][k] = a.a;
    cb[0][k] = b.r, cb[1][k] = b.g, cb[2][k] = b.b, cb[3][k] = b.a;
    width[k] = l.st->line_width;
    if (!l.st->line_smooth) scalar |= M(1u << k);
    if (l.st->shade_model == ShadeModel::Flat) flat |= M(1u << k);
  }
  const F a_x = _mm256_load_ps(ax), a_y = _mm256_load_ps(ay), b_x = _mm256_load_ps(bx), b_y = _mm256_load_ps(by);

  // finite_xy() of both ends and finite depths: abs compares, false for NaN.
  const F abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const F max_coord = _mm256_set1_ps(kMaxCoord), inf = _mm256_set1_ps(std::numeric_limits<float>::infinity());
  const auto below = [&](F v, F limit) { return lt(_mm256_and_ps(v, abs_mask), limit); };
  M kept = M((1u << n) - 1u);
  kept &= below(a_x, max_coord) & below(a_y, max_coord) & below(b_x, max_coord) & below(b_y, max_coord);
  kept &= below(_mm256_load_ps(az), inf) & below(_mm256_load_ps(bz), inf);

  LaneValues lv;
  const F dx = fsub(b_x, a_x), dy = fsub(b_y, a_y);
  _mm256_store_ps(lv.dx, dx);
  _mm256_store_ps(lv.dy, dy);
  _mm256_store_ps(lv.len2, fadd(fmul(dx, dx), fmul(dy, dy)));
  for (int c = 0; c < 4; ++c) {
    const F c_a = vertex_color(_mm256_load_ps(ca[c])), c_b = vertex_color(_mm256_load_ps(cb[c]));
    _mm256_store_ps(lv.c0[c], pick(flat, c_b, c_a));
    _mm256_store_ps(lv.c1[c], c_b);
  }

  // make_smooth_line_geometry(): the direction and length in double.
  const D dx_d = _mm512_sub_pd(_mm512_cvtps_pd(b_x), _mm512_cvtps_pd(a_x));
  const D dy_d = _mm512_sub_pd(_mm512_cvtps_pd(b_y), _mm512_cvtps_pd(a_y));
  const D len_d = _mm512_sqrt_pd(_mm512_add_pd(_mm512_mul_pd(dx_d, dx_d), _mm512_mul_pd(dy_d, dy_d)));
  kept &= _mm512_cmp_pd_mask(len_d, _mm512_set1_pd(1e-6), _CMP_GE_OQ);
  const D ux_d = _mm512_div_pd(dx_d, len_d), uy_d = _mm512_div_pd(dy_d, len_d);
  _mm512_store_pd(lv.ux_d, ux_d);
  _mm512_store_pd(lv.uy_d, uy_d);
  _mm512_store_pd(lv.len_d, len_d);
  const M precise = _mm512_cmp_pd_mask(len_d, _mm512_set1_pd(kPreciseLineLength), _CMP_GT_OQ);
  const F ux = _mm512_cvtpd_ps(ux_d), uy = _mm512_cvtpd_ps(uy_d);
  const F hw = fmul(_mm256_set1_ps(0.5f), _mm256_load_ps(width));
  _mm256_store_ps(lv.ux, ux);
  _mm256_store_ps(lv.uy, uy);
  _mm256_store_ps(lv.len, _mm512_cvtpd_ps(len_d));
  _mm256_store_ps(lv.hw, hw);

  // The rectangle's corners, its edges' slopes and the box of the pixels
  // whose squares meet it.
  const F hx = fmul(_mm256_xor_ps(uy, _mm256_set1_ps(-0.0f)), hw), hy = fmul(ux, hw);
  const F xs[4] = {fadd(a_x, hx), fadd(b_x, hx), fsub(b_x, hx), fsub(a_x, hx)};
  const F ys[4] = {fadd(a_y, hy), fadd(b_y, hy), fsub(b_y, hy), fsub(a_y, hy)};
  F x0 = xs[0], x1 = xs[0], y0 = ys[0], y1 = ys[0];
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    _mm256_store_ps(lv.corner_x[i], xs[i]);
    _mm256_store_ps(lv.corner_y[i], ys[i]);
    const M slanted = _mm256_cmp_ps_mask(ys[j], ys[i], _CMP_NEQ_UQ);
    _mm256_store_ps(lv.slope[i], pick(slanted, _mm256_div_ps(fsub(xs[j], xs[i]), fsub(ys[j], ys[i])),
                                      _mm256_setzero_ps()));
    if (i == 0) continue;
    x0 = pick(lt(xs[i], x0), xs[i], x0);  // std::min(x0, xs[i])
    x1 = pick(lt(x1, xs[i]), xs[i], x1);  // std::max(x1, xs[i])
    y0 = pick(lt(ys[i], y0), ys[i], y0);
    y1 = pick(lt(y1, ys[i]), ys[i], y1);
  }
  // clip_rect() of the box.
  const I b0 = _mm256_max_epi32(floor_plus(x0, -1), _mm256_setzero_si256());
  const I b1 = _mm256_max_epi32(floor_plus(y0, -1), _mm256_setzero_si256());
  const I b2 = _mm256_min_epi32(floor_plus(x1, 1), _mm256_set1_epi32(fb_width - 1));
  const I b3 = _mm256_min_epi32(floor_plus(y1, 1), _mm256_set1_epi32(fb_height - 1));
  kept &= ~(_mm256_cmpgt_epi32_mask(b0, b2) | _mm256_cmpgt_epi32_mask(b1, b3));
  _mm256_store_si256(reinterpret_cast<I*>(lv.box[0]), b0);
  _mm256_store_si256(reinterpret_cast<I*>(lv.box[1]), b1);
  _mm256_store_si256(reinterpret_cast<I*>(lv.box[2]), b2);
  _mm256_store_si256(reinterpret_cast<I*>(lv.box[3]), b3);

  unsigned result = 0;
  // An aliased lane may be kept where the smooth rectangle is not (or the
  // other way round): the scalar copy decides for it.
  for (unsigned m = unsigned(kept | (scalar & ((1u << n) - 1u))); m; m &= m - 1) {
    const int k = __builtin_ctz(m);
    const LineInput& li = in[k];
    LineSetup& l = *out[k];
    if (scalar & (1u << k)) {
      if (kAvx2Setup.line(li.ends[0], li.ends[1], *li.st, fb_width, fb_height, li.state, l)) result |= 1u << k;
      continue;
    }
    l.x0 = ax[k], l.y0 = ay[k], l.x1 = bx[k], l.y1 = by[k], l.z0 = az[k], l.z1 = bz[k];
    for (int c = 0; c < 4; ++c) l.c0[c] = lv.c0[c][k], l.c1[c] = lv.c1[c][k];
    l.dx = lv.dx[k], l.dy = lv.dy[k], l.len2 = lv.len2[k];
    l.smooth = true;
    l.state = li.state;
    SmoothLineGeometry& g = l.geom;
    g.x0 = ax[k], g.y0 = ay[k], g.ux = lv.ux[k], g.uy = lv.uy[k], g.len = lv.len[k], g.hw = lv.hw[k];
    g.precise = (precise >> k) & 1;
    g.ux_d = lv.ux_d[k], g.uy_d = lv.uy_d[k], g.len_d = lv.len_d[k];
    for (int i = 0; i < 4; ++i)
      l.corner_x[i] = lv.corner_x[i][k], l.corner_y[i] = lv.corner_y[i][k], l.edge_slope[i] = lv.slope[i][k];
    l.box = {lv.box[0][k], lv.box[1][k], lv.box[2][k], lv.box[3][k]};
    result |= 1u << k;
  }
  return result;
}

}  // namespace refsplat::detail

REFSPLAT_TARGET_POP()

#endif  // __x86_64__
