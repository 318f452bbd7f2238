// smooth_row_span() of sixteen rows at once, for the wide tier's smooth
// lines (private header of smooth_line_avx512.cpp; tests/row_spans16_test.cpp
// checks it against the scalar span on its own).
//
// Include it only inside a REFSPLAT_TARGET_PUSH() region for AVX-512 F, BW,
// DQ and VL, after polygon16_avx512_p.h (its lane operations): everything
// here has internal linkage and that region's target.
#pragma once

namespace refsplat::detail {
namespace {  // NOLINT: internal linkage, compiled for the including region's ISA

WIDE __m512i floor_i(V v) { return _mm512_cvttps_epi32(_mm512_roundscale_ps(v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)); }
// min2() and max2(): vminps(b, a) is (b < a) ? b : a, NaN and signed zeros
// included (the second operand whenever the compare is false), and
// vmaxps(b, a) is (b > a) ? b : a.
WIDE V min_w(V a, V b) { return _mm512_min_ps(b, a); }
WIDE V max_w(V a, V b) { return _mm512_max_ps(b, a); }

// smooth_row_span() of rows py..py+15 (those <= r.y1): the lanes with
// pixels, and their spans in lo and hi.
WIDE M row_spans16(const LineSetup& l, int py, const PixelRect& r, int lo[16], int hi[16]) {
  const V b0 = _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(py), _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15)));
  const V b1 = add(b0, set1(1.0f));
  // Each edge's extent in a pair of its own, then the four pairs combined:
  // the running pair of smooth_row_range() made one long chain of
  // dependent compares (twelve widenings), which a short line's one call
  // waited on. The result is the same: a widening takes x only when it is
  // below (above) the pair, so NaN never enters one, and the minimum of a
  // set of other floats does not depend on the order it is taken in but
  // for the sign of a zero, which nothing after this tells apart.
  V emin[4], emax[4];
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    V lo = set1(3.0e38f), hi = set1(-3.0e38f);
    // lo = (m && x < lo) ? x : lo, in one masked vminps (min_w() above);
    // a masked compare and a masked move were twice the operations.
    auto widen = [&](M m, V x) {
      lo = _mm512_mask_min_ps(lo, m, x, lo);
      hi = _mm512_mask_max_ps(hi, m, x, hi);
    };
    const V cx = set1(l.corner_x[i]), cy = set1(l.corner_y[i]), slope = set1(l.edge_slope[i]);
    widen(M(ge(cy, b0) & le(cy, b1)), cx);
    const V ylo = set1(min2(l.corner_y[i], l.corner_y[j])), yhi = set1(max2(l.corner_y[i], l.corner_y[j]));
    widen(M(gt(b0, ylo) & lt(b0, yhi)), add(cx, mul(sub(b0, cy), slope)));
    widen(M(gt(b1, ylo) & lt(b1, yhi)), add(cx, mul(sub(b1, cy), slope)));
    emin[i] = lo, emax[i] = hi;
  }
  V xmin = min_w(min_w(emin[0], emin[1]), min_w(emin[2], emin[3]));
  V xmax = max_w(max_w(emax[0], emax[1]), max_w(emax[2], emax[3]));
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

}  // namespace
}  // namespace refsplat::detail
