// Sixteen lanes of AVX-512 floats, and clipped_area()'s polygon clip for
// sixteen pixels at once (private header of the wide tier's smooth lines,
// smooth_line_avx512.cpp; tests/polygon16_test.cpp checks it on its own).
//
// Include it only inside a REFSPLAT_TARGET_PUSH() region for AVX-512 F, BW,
// DQ and VL (simd_target_p.h), after every other header and <immintrin.h>:
// everything here has internal linkage and that region's target. WIDE marks
// the lane functions (always inlined, but in sanitizer builds: REFSPLAT_ALWAYS_INLINE
// in simd_target_p.h); the includer may use it too.
#pragma once

namespace refsplat::detail {
namespace {  // NOLINT: internal linkage, compiled for the including region's ISA

#define WIDE REFSPLAT_ALWAYS_INLINE inline

using V = __m512;
using M = __mmask16;

WIDE V set1(float v) { return _mm512_set1_ps(v); }
WIDE V add(V a, V b) { return _mm512_add_ps(a, b); }
WIDE V sub(V a, V b) { return _mm512_sub_ps(a, b); }
WIDE V mul(V a, V b) { return _mm512_mul_ps(a, b); }
WIDE V div(V a, V b) { return _mm512_div_ps(a, b); }
WIDE M lt(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
WIDE M gt(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
WIDE M le(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LE_OQ); }
WIDE M ge(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GE_OQ); }
WIDE V select(M m, V a, V b) { return _mm512_mask_blend_ps(m, b, a); }
// clamp01(): v > 0 ? (v < 1 ? v : 1) : 0, NaN -> 0, in one vminps and one
// vmaxps instead of two compares and two blends. vminps(a, b) is
// (a < b) ? a : b, so m = min(1, v) is v itself when v is NaN, below 1 or a
// zero, and vmaxps(m, 0), m > 0 ? m : 0, is +0 exactly when v is not above
// 0, NaN and -0 included, as clamp01() gives.
WIDE V clamp01_w(V v) { return _mm512_max_ps(_mm512_min_ps(set1(1.0f), v), _mm512_setzero_ps()); }

// clipped_area() of sixteen pixels at once. The scalar clip compacts each
// polygon as it clips; sixteen polygons of different lengths cannot be
// compacted in registers, so here a polygon keeps a fixed number of slots,
// and a slot the clip removes becomes a filler: a copy of the next vertex
// the clip keeps, round the polygon.
// - A filler adds an edge of length zero to the area's sum: its cross
//   product is +0, and a sum from +0 never becomes -0, so the sum is the
//   compacted polygon's bit for bit.
// - A filler and its vertex have the same distance to every plane, so they
//   never make a crossing.
// - Where the scalar clip is left with fewer than three vertices (and
//   returns 0), the sum here is 0 too: two points' edges there and back
//   are r and -r exactly.
// Each clip keeps slot i's vertex if inside and turns it into a filler
// otherwise, and puts its one exit crossing after the exit slot. That
// assumes one exit and one entry (a convex polygon): a lane the rounding
// makes cross a plane more often is returned in `fallback` for the scalar
// clip, as are lanes whose offsets are not finite and below 1e30 (so that
// every distance, difference and crossing is finite).
struct Polygon16 {
  V x[8], y[8];
  int n = 4;

  WIDE Polygon16() {
    const float sx[4] = {0, 1, 1, 0}, sy[4] = {0, 0, 1, 1};
    for (int i = 0; i < 4; ++i) x[i] = set1(sx[i]), y[i] = set1(sy[i]);
  }

  // clip_half_plane() by d(p) = p.x*kx + p.y*ky + k0 >= 0 in the lanes of
  // `on` (the others keep their polygon), for a polygon of N slots.
  template <int N>
  WIDE void clip_n(V kx, V ky, V k0, M on, M& fallback) {
    const V zero = _mm512_setzero_ps();
    V d[N];
    M in[N];
    for (int i = 0; i < N; ++i) {
      d[i] = add(add(mul(x[i], kx), mul(y[i], ky)), k0);
      in[i] = M(ge(d[i], zero) | ~on);
    }
    V exit_x = zero, exit_y = zero, entry_x = x[0], entry_y = y[0];
    __m512i exit_at = _mm512_set1_epi32(N);
    M exits = 0, entries = 0;
    for (int i = 0; i < N; ++i) {
      const int j = i + 1 < N ? i + 1 : 0;
      const M exit = M(in[i] & ~in[j]), entry = M(~in[i] & in[j]);
      if (!(exit | entry)) continue;
      const V t = div(d[i], sub(d[i], d[j]));
      const V cx = add(x[i], mul(t, sub(x[j], x[i]))), cy = add(y[i], mul(t, sub(y[j], y[i])));
      fallback |= M((exits & exit) | (entries & entry));
      exits |= exit, entries |= entry;
      exit_x = _mm512_mask_mov_ps(exit_x, exit, cx), exit_y = _mm512_mask_mov_ps(exit_y, exit, cy);
      entry_x = _mm512_mask_mov_ps(entry_x, entry, cx), entry_y = _mm512_mask_mov_ps(entry_y, entry, cy);
      exit_at = _mm512_mask_mov_epi32(exit_at, exit, _mm512_set1_epi32(i));
    }
    // Slot i: its vertex if inside, else the entry crossing (the entry slot's
    // own output, and the filler of every slot before it round the polygon).
    // Slot N repeats slot 0: the filler at the polygon's end. The exit
    // crossing goes after the exit slot; the slots after it move up one.
    V px[N + 1], py[N + 1];
    for (int i = 0; i < N; ++i) px[i] = select(in[i], x[i], entry_x), py[i] = select(in[i], y[i], entry_y);
    px[N] = px[0], py[N] = py[0];
    const __m512i after_exit = _mm512_add_epi32(exit_at, _mm512_set1_epi32(1));
    x[0] = px[0], y[0] = py[0];
    for (int i = 1; i <= N; ++i) {
      const M keep = _mm512_cmpgt_epi32_mask(after_exit, _mm512_set1_epi32(i));
      const M is_exit = _mm512_cmpeq_epi32_mask(after_exit, _mm512_set1_epi32(i));
      x[i] = select(keep, px[i], select(is_exit, exit_x, px[i - 1]));
      y[i] = select(keep, py[i], select(is_exit, exit_y, py[i - 1]));
    }
    n = N + 1;
  }

  WIDE void clip(V kx, V ky, V k0, M on, M& fallback) {
    switch (n) {
      case 4: return clip_n<4>(kx, ky, k0, on, fallback);
      case 5: return clip_n<5>(kx, ky, k0, on, fallback);
      case 6: return clip_n<6>(kx, ky, k0, on, fallback);
      default: return clip_n<7>(kx, ky, k0, on, fallback);  // the fourth clip: 7 -> 8
    }
  }

  // The area of the polygon (the shoelace sum in the scalar's order),
  // clamped to [0, 1].
  WIDE V area() const {
    V twice = _mm512_setzero_ps();
    for (int i = 0; i < n; ++i) {
      const int j = i + 1 < n ? i + 1 : 0;
      twice = add(twice, sub(mul(x[i], y[j]), mul(x[j], y[i])));
    }
    return clamp01_w(mul(set1(0.5f), twice));
  }
};

}  // namespace
}  // namespace refsplat::detail
