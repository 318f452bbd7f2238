// The wide tier's smooth-line kernel (AVX-512 F, BW, DQ, VL; no FMA).
//
// A short line's rows hold a few pixels each: the simd tier's row groups of
// eight are mostly empty on a steep line. Here a line's candidate pixels
// (each row's span, smooth_row_span()) are first packed into one list across
// rows, and the list is computed sixteen lanes at a time, each lane with its
// own row. The lanes an end of the rectangle crosses are queued and clipped
// after the rest (Polygon16, sixteen polygons at a time). The fragments
// of one line are distinct pixels, so the order they are written in within a
// line does not change a bit; lines are drawn in order.
//
// Every lane performs the scalar operations of coverage(), parameter(),
// line_color() and line_depth() in the same order (mul and add apart,
// compares and selects exact), so the fragments are the reference's bit for
// bit (raster_paths_test). As in fast_triangle_avx512.cpp, every header is
// included before the target region opens and the kernels have internal
// linkage; they are selected only when the CPU reports the four extensions.
#include <algorithm>
#include <cstdint>
#include <utility>

#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/line_coverage_p.h"
#include "raster/simd_target_p.h"
#include "raster/smooth_line_row_p.h"
#include "raster/tile_raster_p.h"

#if defined(__x86_64__)

#include "raster/avx512_p.h"

REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)

#include "raster/polygon16_avx512_p.h"  // the lane operations and the clip
#include "raster/line_fragments_avx512_p.h"

namespace refsplat::detail {

namespace {

// square_cdf() for sixteen values of c, its per-line constants (those of the
// normal) set once: every branch computed, then chosen in the scalar's
// order of precedence (the last select wins).
struct Cdf {
  V a, b, lo, total, two_ab, half_a;

  WIDE explicit Cdf(float nx, float ny) {
    const float ax = std::fabs(nx), ay = std::fabs(ny);
    float ka = ax < ay ? ax : ay;
    const float kb = ax < ay ? ay : ax;
    if (ka < 1e-6f) ka = 0.0f;
    a = set1(ka), b = set1(kb), total = set1(ka + kb), two_ab = set1(2.0f * ka * kb), half_a = set1(0.5f * ka);
    lo = set1((nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f));
  }

  WIDE V operator()(V c) const {
    const V one = set1(1.0f), zero = _mm512_setzero_ps();
    const V v = sub(c, lo);
    const V r = sub(total, v);
    V res = sub(one, div(mul(r, r), two_ab));
    res = select(le(v, b), div(sub(v, half_a), b), res);
    res = select(lt(v, a), div(mul(v, v), two_ab), res);
    res = select(ge(v, total), one, res);
    return select(le(v, zero), zero, res);
  }
};

// The lists a pass fills: its candidate pixels (at most kPass), those
// queued for the clip, and the fragments.
struct Lists {
  alignas(64) int cx[kPass + 16], cy[kPass + 16];    // candidates
  alignas(64) int qx[kPass + 16], qy[kPass + 16];    // queued for the clip
  Fragments out;
  int candidates = 0, queued = 0;
};

// Two halves of eight floats as one vector of sixteen.
WIDE V join8(const __m256 v[2]) { return _mm512_insertf32x8(_mm512_castps256_ps512(v[0]), v[1], 1); }

struct LineLanes {
  const LineSetup& l;
  Cdf cdf;
  V ux, uy, len, hw, neg_hw, x0, y0, ku_min, ku_max, kn_min, kn_max;
  __m512d x0_d, y0_d, ux_d, uy_d, len_d;  // a long line's (coverage_precise())

  WIDE explicit LineLanes(const LineSetup& line) : l(line), cdf(-line.geom.uy, line.geom.ux) {
    const SmoothLineGeometry& g = l.geom;
    const float nx = -g.uy, ny = g.ux;
    ux = set1(g.ux), uy = set1(g.uy), len = set1(g.len), hw = set1(g.hw), neg_hw = set1(-g.hw);
    x0 = set1(g.x0), y0 = set1(g.y0);
    x0_d = _mm512_set1_pd(double(g.x0)), y0_d = _mm512_set1_pd(double(g.y0));
    ux_d = _mm512_set1_pd(g.ux_d), uy_d = _mm512_set1_pd(g.uy_d), len_d = _mm512_set1_pd(g.len_d);
    ku_min = set1((g.ux < 0.0f ? g.ux : 0.0f) + (g.uy < 0.0f ? g.uy : 0.0f));
    ku_max = set1((g.ux > 0.0f ? g.ux : 0.0f) + (g.uy > 0.0f ? g.uy : 0.0f));
    kn_min = set1((nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f));
    kn_max = set1((nx > 0.0f ? nx : 0.0f) + (ny > 0.0f ? ny : 0.0f));
  }

  // parameter(), line_color() and line_depth() of the lanes in `emit`,
  // appended to the fragment list.
  WIDE void emit_fragments(Lists& f, __m512i xi, __m512i yi, V cov, M emit) const {
    const V one = set1(1.0f), zero = _mm512_setzero_ps(), half = set1(0.5f);
    const V cx = sub(add(_mm512_cvtepi32_ps(xi), half), x0);
    const V cy = sub(add(_mm512_cvtepi32_ps(yi), half), y0);
    V t = div(add(mul(cx, ux), mul(cy, uy)), len);
    t = select(gt(t, zero), select(lt(t, one), t, one), zero);
    append_fragments(f.out, l, xi, yi, t, cov, emit);
  }

  // coverage()'s classification of sixteen pixels: the start's and the
  // end's offsets along u (s, e) and the start's along n (on) from each
  // pixel's corner, and the masks of the tests on them. A long line takes
  // coverage_precise()'s offsets, in double and then rounded.
  struct Ends {
    V s, e, on;
    M outside, between, start, end;
  };

  WIDE Ends ends16(__m512i xi, __m512i yi) const {
    const V zero = _mm512_setzero_ps();
    Ends r;
    if (!l.geom.precise) {
      const V ox = sub(x0, _mm512_cvtepi32_ps(xi)), oy = sub(y0, _mm512_cvtepi32_ps(yi));
      const V ou = add(mul(ox, ux), mul(oy, uy));
      r.on = sub(mul(oy, ux), mul(ox, uy));
      const V umin = sub(ku_min, ou), umax = sub(ku_max, ou);
      const V nmin = sub(kn_min, r.on), nmax = sub(kn_max, r.on);
      r.outside = M(le(umax, zero) | ge(umin, len) | le(nmax, neg_hw) | ge(nmin, hw));
      r.between = M(ge(umin, zero) & le(umax, len));
      r.start = lt(umin, zero), r.end = gt(umax, len);
      r.s = ou, r.e = add(ou, len);
      return r;
    }
    __m256 s8[2], e8[2], on8[2];
    for (int h = 0; h < 2; ++h) {
      const __m256i xh = h ? _mm512_extracti32x8_epi32(xi, 1) : _mm512_castsi512_si256(xi);
      const __m256i yh = h ? _mm512_extracti32x8_epi32(yi, 1) : _mm512_castsi512_si256(yi);
      const __m512d ox = _mm512_sub_pd(x0_d, _mm512_cvtepi32_pd(xh)), oy = _mm512_sub_pd(y0_d, _mm512_cvtepi32_pd(yh));
      const __m512d ou = _mm512_add_pd(_mm512_mul_pd(ox, ux_d), _mm512_mul_pd(oy, uy_d));
      s8[h] = _mm512_cvtpd_ps(ou);
      e8[h] = _mm512_cvtpd_ps(_mm512_add_pd(ou, len_d));
      on8[h] = _mm512_cvtpd_ps(_mm512_sub_pd(_mm512_mul_pd(oy, ux_d), _mm512_mul_pd(ox, uy_d)));
    }
    r.s = join8(s8), r.e = join8(e8), r.on = join8(on8);
    const V nmin = sub(kn_min, r.on), nmax = sub(kn_max, r.on);
    r.outside = M(le(ku_max, r.s) | ge(ku_min, r.e) | le(nmax, neg_hw) | ge(nmin, hw));
    r.between = M(ge(ku_min, r.s) & le(ku_max, r.e));
    r.start = lt(ku_min, r.s), r.end = gt(ku_max, r.e);
    return r;
  }

  // Candidates i..i+15: the closed form where no end crosses the pixel;
  // the others are queued for the clip.
  WIDE void candidates16(Lists& f, int i) const {
    const V zero = _mm512_setzero_ps();
    const M valid = M(f.candidates - i >= 16 ? 0xffff : (1u << (f.candidates - i)) - 1u);
    const __m512i xi = _mm512_load_si512(f.cx + i), yi = _mm512_load_si512(f.cy + i);
    const Ends d = ends16(xi, yi);
    const M inside = M(valid & ~d.outside);
    const M clipped = M(inside & ~d.between);
    if (clipped) {
      _mm512_mask_compressstoreu_epi32(f.qx + f.queued, clipped, xi);
      _mm512_mask_compressstoreu_epi32(f.qy + f.queued, clipped, yi);
      f.queued += __builtin_popcount(unsigned(clipped));
    }
    const M closed = M(inside & d.between);
    if (!closed) return;
    V area = sub(cdf(add(d.on, hw)), cdf(sub(d.on, hw)));
    area = select(gt(area, zero), area, zero);
    const M emit = M(closed & gt(area, zero));
    if (emit) emit_fragments(f, xi, yi, area, emit);
  }

  // The queued pixels, an end crossing each: clipped_area()'s four planes.
  WIDE void queued16(Lists& f, int i) const {
    const int count = std::min(16, f.queued - i);
    const M valid = M(count == 16 ? 0xffff : (1u << count) - 1u);
    const __m512i xi = _mm512_load_si512(f.qx + i), yi = _mm512_load_si512(f.qy + i);
    const V zero = _mm512_setzero_ps();
    const Ends d = ends16(xi, yi);
    const V nmin = sub(kn_min, d.on), nmax = sub(kn_max, d.on);
    const SmoothLineGeometry& g = l.geom;
    const V nx = set1(-g.uy), ny = set1(g.ux);
    const V neg = set1(-0.0f);
    const auto negate = [&](V v) { return _mm512_xor_ps(v, neg); };
    Polygon16 p;
    const V big = set1(1e30f);
    M fallback = M(valid & ~(lt(_mm512_abs_ps(d.s), big) & lt(_mm512_abs_ps(d.e), big) & lt(_mm512_abs_ps(d.on), big)));
    if (!(g.hw < 1e30f && g.len < 1e30f)) fallback = valid;
    const M start = M(valid & d.start), end = M(valid & d.end);
    const M low = M(valid & lt(nmin, neg_hw)), high = M(valid & gt(nmax, hw));
    if (start) p.clip(ux, uy, negate(d.s), start, fallback);
    if (end) p.clip(negate(ux), negate(uy), d.e, end, fallback);
    if (low) p.clip(nx, ny, sub(hw, d.on), low, fallback);
    if (high) p.clip(negate(nx), negate(ny), add(hw, d.on), high, fallback);
    V cov = p.area();
    if (fallback & valid) {
      alignas(64) float cv[16];
      _mm512_store_ps(cv, cov);
      for (unsigned m = fallback & valid; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        cv[k] = coverage(g, f.qx[i + k], f.qy[i + k]);
      }
      cov = _mm512_load_ps(cv);
    }
    const M emit = M(gt(cov, zero) & valid);
    if (emit) emit_fragments(f, xi, yi, cov, emit);
  }

  // Computes the candidates gathered so far and writes their fragments.
  template <class Writes>
  WIDE uint64_t drain(Lists& f, const Writes& writes) const {
    f.queued = f.out.count = 0;
    for (int i = 0; i < f.candidates; i += 16) candidates16(f, i);
    for (int i = 0; i < f.queued; i += 16) queued16(f, i);
    writes(f.out);
    f.candidates = 0;
    return uint64_t(f.out.count);
  }
};

WIDE __m512i floor_i(V v) { return _mm512_cvttps_epi32(_mm512_roundscale_ps(v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)); }
WIDE V min_w(V a, V b) { return select(lt(b, a), b, a); }  // min2()
WIDE V max_w(V a, V b) { return select(gt(b, a), b, a); }  // max2()

// smooth_row_span() of rows py..py+15 (those <= r.y1): the lanes with
// pixels, and their spans in lo and hi.
WIDE M row_spans16(const LineSetup& l, int py, const PixelRect& r, int lo[16], int hi[16]) {
  const V b0 = _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(py), _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15)));
  const V b1 = add(b0, set1(1.0f));
  V xmin = set1(3.0e38f), xmax = set1(-3.0e38f);
  auto widen = [&](M m, V x) {
    xmin = _mm512_mask_mov_ps(xmin, m, min_w(xmin, x));
    xmax = _mm512_mask_mov_ps(xmax, m, max_w(xmax, x));
  };
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    const V cx = set1(l.corner_x[i]), cy = set1(l.corner_y[i]), slope = set1(l.edge_slope[i]);
    widen(M(ge(cy, b0) & le(cy, b1)), cx);
    const V ylo = set1(min2(l.corner_y[i], l.corner_y[j])), yhi = set1(max2(l.corner_y[i], l.corner_y[j]));
    widen(M(gt(b0, ylo) & lt(b0, yhi)), add(cx, mul(sub(b0, cy), slope)));
    widen(M(gt(b1, ylo) & lt(b1, yhi)), add(cx, mul(sub(b1, cy), slope)));
  }
  const V bx0 = set1(float(l.box.x0) - 1.0f), bx1 = set1(float(l.box.x1) + 1.0f);
  xmin = select(ge(xmin, bx0), xmin, bx0);
  xmax = select(le(xmax, bx1), xmax, bx1);
  const V slack = add(set1(1e-3f), mul(set1(1e-6f), max_w(_mm512_abs_ps(xmin), _mm512_abs_ps(xmax))));
  const __m512i lo_i = _mm512_max_epi32(floor_i(sub(xmin, slack)), _mm512_set1_epi32(r.x0));
  const __m512i hi_i = _mm512_min_epi32(floor_i(add(xmax, slack)), _mm512_set1_epi32(r.x1));
  _mm512_storeu_si512(lo, lo_i);
  _mm512_storeu_si512(hi, hi_i);
  const int rows = std::min(16, r.y1 - py + 1);
  return M(~gt(xmin, xmax) & _mm512_cmple_epi32_mask(lo_i, hi_i) & ((1u << rows) - 1u));
}

template <class Writes>
uint64_t raster_smooth_wide(const LineSetup& l, const PixelRect& r, const Writes& write) {
  const LineLanes lanes(l);
  Lists f;
  uint64_t n = 0;
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (int py0 = r.y0; py0 <= r.y1; py0 += 16) {
    alignas(64) int lo[16], hi[16];
    for (unsigned rows = row_spans16(l, py0, r, lo, hi); rows; rows &= rows - 1) {
      const int k = __builtin_ctz(rows);
      const __m512i row = _mm512_set1_epi32(py0 + k);
      for (int x = lo[k]; x <= hi[k]; x += 16) {
        if (f.candidates + 16 > kPass) n += lanes.drain(f, write);
        _mm512_storeu_si512(f.cx + f.candidates, _mm512_add_epi32(_mm512_set1_epi32(x), iota));
        _mm512_storeu_si512(f.cy + f.candidates, row);
        f.candidates += std::min(16, hi[k] - x + 1);
      }
    }
  }
  if (f.candidates) n += lanes.drain(f, write);
  return n;
}

template <BlendKind BL, DepthKind DP, bool U8>
uint64_t raster_smooth_wide(const LineSetup& l, const PipelineState&, Framebuffer& fb, const PixelRect& clip) {
  const PixelRect r = intersect(l.box, clip);
  if (r.empty()) return 0;
  if constexpr (U8)
    return raster_smooth_wide(l, r, ScalarWrites<BL, DP>{fb});
  else
    return raster_smooth_wide(l, r, FloatWrites<BL, DP>(fb));
}

// Aliased lines have their own table (aliased_line_avx512.cpp).
template <size_t I>
constexpr LineRasterFn entry() {
  if constexpr (!line_key_smooth(I))
    return nullptr;
  else
    return &raster_smooth_wide<line_key_blend(I), line_key_depth(I), line_key_u8(I)>;
}

template <size_t... I>
constexpr LineKernels make_table(std::index_sequence<I...>) {
  return {entry<I>()...};
}

#undef WIDE

}  // namespace

constinit const LineKernels kWideLineKernels = make_table(std::make_index_sequence<kLineKeys>{});

}  // namespace refsplat::detail

REFSPLAT_TARGET_POP()

#else  // not x86-64: no AVX-512 kernels; every entry empty, so the simd or scalar tier draws (the same bytes)

namespace refsplat::detail {

constinit const LineKernels kWideLineKernels{};

}  // namespace refsplat::detail

#endif
