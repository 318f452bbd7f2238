// The wide tier's smooth-line kernel (AVX-512 F, BW, DQ, VL; no FMA).
//
// A short line's rows hold a few pixels each: the simd tier's row groups of
// eight are mostly empty on a steep line. Here the candidate pixels (each
// row's span, smooth_row_span()) of a run of lines (LineBatchFn: up to
// sixteen lines a pass) are first packed into one list across rows and
// lines, and the list is computed sixteen lanes at a time, each lane with
// its own row and its own line's values (LineTable). The lanes an end of
// the rectangle crosses are queued and clipped after the rest (Polygon16,
// sixteen polygons at a time). A line bundle's lines are about 3 pixels
// long, so one line alone left most of the lanes of both steps empty.
// Fragments are written line by line, in the run's order; within a line
// they are distinct pixels, so their order there does not change a bit.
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
#include "raster/smooth_row_spans16_avx512_p.h"

namespace refsplat::detail {

namespace {

// The per-line values of up to sixteen lines, a slot each, for the lanes of
// a pass: a lane reads its line's value with one permute by its slot. So a
// group of sixteen lanes can hold the pixels of several short lines (a line
// bundle's lines are 3 pixels long: 7 candidates, 4 of them queued for the
// clip), and every lane still computes with its own line's values.
constexpr int kSlots = 16;

struct LineTable {
  alignas(64) float ux[kSlots], uy[kSlots], len[kSlots], hw[kSlots], x0[kSlots], y0[kSlots];
  // The ranges of the pixel corners' projections on u and on n; kn_min is
  // also square_cdf()'s lo (the same sum over the normal's components).
  alignas(64) float ku_min[kSlots], ku_max[kSlots], kn_min[kSlots], kn_max[kSlots];
  // square_cdf()'s per-line constants (those of the normal).
  alignas(64) float a[kSlots], b[kSlots], total[kSlots], two_ab[kSlots], half_a[kSlots];
  alignas(64) float c0[5][kSlots], c1[5][kSlots];  // the ends' colours, then depths
  alignas(64) double x0_d[kSlots], y0_d[kSlots], ux_d[kSlots], uy_d[kSlots], len_d[kSlots];  // coverage_precise()'s
  alignas(64) int precise[kSlots] = {};  // -1 for a long line (coverage_precise()), else 0
  const LineSetup* line[kSlots];
  int n = 0;

  // Takes a slot for line l, its values computed as the scalar does.
  WIDE int add(const LineSetup& l) {
    const int k = n++;
    const SmoothLineGeometry& g = l.geom;
    const float nx = -g.uy, ny = g.ux;
    ux[k] = g.ux, uy[k] = g.uy, len[k] = g.len, hw[k] = g.hw, x0[k] = g.x0, y0[k] = g.y0;
    ku_min[k] = (g.ux < 0.0f ? g.ux : 0.0f) + (g.uy < 0.0f ? g.uy : 0.0f);
    ku_max[k] = (g.ux > 0.0f ? g.ux : 0.0f) + (g.uy > 0.0f ? g.uy : 0.0f);
    kn_min[k] = (nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f);
    kn_max[k] = (nx > 0.0f ? nx : 0.0f) + (ny > 0.0f ? ny : 0.0f);
    const float ax = std::fabs(nx), ay = std::fabs(ny);
    float ka = ax < ay ? ax : ay;
    const float kb = ax < ay ? ay : ax;
    if (ka < 1e-6f) ka = 0.0f;
    a[k] = ka, b[k] = kb, total[k] = ka + kb, two_ab[k] = 2.0f * ka * kb, half_a[k] = 0.5f * ka;
    for (int ch = 0; ch < 4; ++ch) c0[ch][k] = l.c0[ch], c1[ch][k] = l.c1[ch];
    c0[4][k] = l.z0, c1[4][k] = l.z1;
    x0_d[k] = double(g.x0), y0_d[k] = double(g.y0), ux_d[k] = g.ux_d, uy_d[k] = g.uy_d, len_d[k] = g.len_d;
    precise[k] = g.precise ? -1 : 0;
    line[k] = &l;
    return k;
  }
};

WIDE V pick(const float* table, __m512i slot) { return _mm512_permutexvar_ps(slot, _mm512_load_ps(table)); }
// Lanes 8h..8h+7's values of a table of doubles.
WIDE __m512d pick_d(const double* table, __m512i slot, int h) {
  const __m256i s8 = h ? _mm512_extracti32x8_epi32(slot, 1) : _mm512_castsi512_si256(slot);
  return _mm512_permutex2var_pd(_mm512_load_pd(table), _mm512_cvtepi32_epi64(s8), _mm512_load_pd(table + 8));
}
WIDE V negate(V v) { return _mm512_xor_ps(v, set1(-0.0f)); }  // -x, bit for bit
// Two halves of eight floats as one vector of sixteen.
WIDE V join8(const __m256 v[2]) { return _mm512_insertf32x8(_mm512_castps256_ps512(v[0]), v[1], 1); }

// square_cdf() for sixteen values of c, each lane with its line's constants:
// every branch computed, then chosen in the scalar's order of precedence
// (the last select wins).
struct Cdf {
  V a, b, lo, total, two_ab, half_a;

  WIDE Cdf(const LineTable& t, __m512i slot)
      : a(pick(t.a, slot)), b(pick(t.b, slot)), lo(pick(t.kn_min, slot)), total(pick(t.total, slot)),
        two_ab(pick(t.two_ab, slot)), half_a(pick(t.half_a, slot)) {}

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

// The lists a pass fills: its candidate pixels (at most kPass) and those
// queued for the clip, each with its line's slot, and the fragments of
// each (with their slots), which are written line by line.
struct Lists {
  alignas(64) int cx[kPass + 16], cy[kPass + 16], cs[kPass + 16];  // candidates
  alignas(64) int qx[kPass + 16], qy[kPass + 16], qs[kPass + 16];  // queued for the clip
  alignas(64) int open_slot[kPass + 16], clipped_slot[kPass + 16];
  Fragments open, clipped;  // the closed form's fragments, and the clip's
  int candidates = 0, queued = 0;
};

// A group's lanes' line values.
struct Lanes {
  __m512i slot;
  V ux, uy, len, hw, x0, y0, ku_min, ku_max, kn_min, kn_max;

  WIDE Lanes(const LineTable& t, __m512i s)
      : slot(s), ux(pick(t.ux, s)), uy(pick(t.uy, s)), len(pick(t.len, s)), hw(pick(t.hw, s)), x0(pick(t.x0, s)),
        y0(pick(t.y0, s)), ku_min(pick(t.ku_min, s)), ku_max(pick(t.ku_max, s)), kn_min(pick(t.kn_min, s)),
        kn_max(pick(t.kn_max, s)) {}
};

// parameter(), line_color() and line_depth() of the lanes in `emit`,
// appended to `out` with their slots.
WIDE void emit_fragments(const LineTable& t, const Lanes& p, Fragments& out, int* slots, __m512i xi, __m512i yi, V cov,
                         M emit) {
  const V half = set1(0.5f);
  const V cx = sub(add(_mm512_cvtepi32_ps(xi), half), p.x0);
  const V cy = sub(add(_mm512_cvtepi32_ps(yi), half), p.y0);
  V u = div(add(mul(cx, p.ux), mul(cy, p.uy)), p.len);
  u = clamp01_w(u);
  V c0[5], c1[5];
  for (int k = 0; k < 5; ++k) c0[k] = pick(t.c0[k], p.slot), c1[k] = pick(t.c1[k], p.slot);
  _mm512_mask_compressstoreu_epi32(slots + out.count, emit, p.slot);
  append_fragments(out, xi, yi, line_colours(c0, c1, u, cov), emit);
}

// coverage()'s classification of sixteen pixels: the start's and the
// end's offsets along u (s, e) and the start's along n (on) from each
// pixel's corner, and the masks of the tests on them. A long line's lanes
// take coverage_precise()'s offsets, in double and then rounded, and its
// tests. Only the valid lanes are asked: a lane past a list's end holds a
// stale slot, whose flag would send the whole group down the double path.
struct Ends {
  V s, e, on;
  M outside, between, start, end;
};

WIDE Ends ends16(const LineTable& t, const Lanes& p, __m512i xi, __m512i yi, M valid) {
  const V zero = _mm512_setzero_ps();
  const V neg_hw = negate(p.hw);
  Ends r;
  const V ox = sub(p.x0, _mm512_cvtepi32_ps(xi)), oy = sub(p.y0, _mm512_cvtepi32_ps(yi));
  const V ou = add(mul(ox, p.ux), mul(oy, p.uy));
  r.on = sub(mul(oy, p.ux), mul(ox, p.uy));
  const V umin = sub(p.ku_min, ou), umax = sub(p.ku_max, ou);
  V nmin = sub(p.kn_min, r.on), nmax = sub(p.kn_max, r.on);
  r.outside = M(le(umax, zero) | ge(umin, p.len) | le(nmax, neg_hw) | ge(nmin, p.hw));
  r.between = M(ge(umin, zero) & le(umax, p.len));
  r.start = lt(umin, zero), r.end = gt(umax, p.len);
  r.s = ou, r.e = add(ou, p.len);
  const M precise = _mm512_mask_test_epi32_mask(
      valid, _mm512_permutexvar_epi32(p.slot, _mm512_load_si512(t.precise)), _mm512_set1_epi32(-1));
  if (!precise) return r;
  __m256 s8[2], e8[2], on8[2];
  for (int h = 0; h < 2; ++h) {
    const __m256i xh = h ? _mm512_extracti32x8_epi32(xi, 1) : _mm512_castsi512_si256(xi);
    const __m256i yh = h ? _mm512_extracti32x8_epi32(yi, 1) : _mm512_castsi512_si256(yi);
    const __m512d ux_d = pick_d(t.ux_d, p.slot, h), uy_d = pick_d(t.uy_d, p.slot, h);
    const __m512d ox_d = _mm512_sub_pd(pick_d(t.x0_d, p.slot, h), _mm512_cvtepi32_pd(xh));
    const __m512d oy_d = _mm512_sub_pd(pick_d(t.y0_d, p.slot, h), _mm512_cvtepi32_pd(yh));
    const __m512d ou_d = _mm512_add_pd(_mm512_mul_pd(ox_d, ux_d), _mm512_mul_pd(oy_d, uy_d));
    s8[h] = _mm512_cvtpd_ps(ou_d);
    e8[h] = _mm512_cvtpd_ps(_mm512_add_pd(ou_d, pick_d(t.len_d, p.slot, h)));
    on8[h] = _mm512_cvtpd_ps(_mm512_sub_pd(_mm512_mul_pd(oy_d, ux_d), _mm512_mul_pd(ox_d, uy_d)));
  }
  const V s = join8(s8), e = join8(e8), on = join8(on8);
  nmin = sub(p.kn_min, on), nmax = sub(p.kn_max, on);
  const M outside = M(le(p.ku_max, s) | ge(p.ku_min, e) | le(nmax, neg_hw) | ge(nmin, p.hw));
  const M between = M(ge(p.ku_min, s) & le(p.ku_max, e));
  const M start = lt(p.ku_min, s), end = gt(p.ku_max, e);
  const auto take = [&](M m, M precise_m) { return M((m & ~precise) | (precise_m & precise)); };
  r.outside = take(r.outside, outside), r.between = take(r.between, between);
  r.start = take(r.start, start), r.end = take(r.end, end);
  r.s = select(precise, s, r.s), r.e = select(precise, e, r.e), r.on = select(precise, on, r.on);
  return r;
}

// Candidates i..i+15: the closed form where no end crosses the pixel;
// the others are queued for the clip.
WIDE void candidates16(const LineTable& t, Lists& f, int i) {
  const V zero = _mm512_setzero_ps();
  const M valid = M(f.candidates - i >= 16 ? 0xffff : (1u << (f.candidates - i)) - 1u);
  const __m512i xi = _mm512_load_si512(f.cx + i), yi = _mm512_load_si512(f.cy + i);
  const Lanes p(t, _mm512_load_si512(f.cs + i));
  const Ends d = ends16(t, p, xi, yi, valid);
  const M inside = M(valid & ~d.outside);
  const M clipped = M(inside & ~d.between);
  if (clipped) {
    _mm512_mask_compressstoreu_epi32(f.qx + f.queued, clipped, xi);
    _mm512_mask_compressstoreu_epi32(f.qy + f.queued, clipped, yi);
    _mm512_mask_compressstoreu_epi32(f.qs + f.queued, clipped, p.slot);
    f.queued += __builtin_popcount(unsigned(clipped));
  }
  const M closed = M(inside & d.between);
  if (!closed) return;
  const Cdf cdf(t, p.slot);
  V area = sub(cdf(add(d.on, p.hw)), cdf(sub(d.on, p.hw)));
  area = _mm512_max_ps(area, zero);  // area > 0 ? area : 0, NaN -> 0
  const M emit = M(closed & gt(area, zero));
  if (emit) emit_fragments(t, p, f.open, f.open_slot, xi, yi, area, emit);
}

// The queued pixels, an end crossing each: clipped_area()'s four planes.
WIDE void queued16(const LineTable& t, Lists& f, int i) {
  const int count = std::min(16, f.queued - i);
  const M valid = M(count == 16 ? 0xffff : (1u << count) - 1u);
  const __m512i xi = _mm512_load_si512(f.qx + i), yi = _mm512_load_si512(f.qy + i);
  const Lanes p(t, _mm512_load_si512(f.qs + i));
  const V zero = _mm512_setzero_ps();
  const Ends d = ends16(t, p, xi, yi, valid);
  const V nmin = sub(p.kn_min, d.on), nmax = sub(p.kn_max, d.on);
  const V nx = negate(p.uy), ny = p.ux;
  Polygon16 poly;
  const V big = set1(1e30f);
  M fallback = M(valid & ~(lt(_mm512_abs_ps(d.s), big) & lt(_mm512_abs_ps(d.e), big) & lt(_mm512_abs_ps(d.on), big)));
  fallback |= M(valid & ~(lt(p.hw, big) & lt(p.len, big)));  // (a line as long or wide as that: every lane)
  const M start = M(valid & d.start), end = M(valid & d.end);
  const M low = M(valid & lt(nmin, negate(p.hw))), high = M(valid & gt(nmax, p.hw));
  if (start) poly.clip(p.ux, p.uy, negate(d.s), start, fallback);
  if (end) poly.clip(negate(p.ux), negate(p.uy), d.e, end, fallback);
  if (low) poly.clip(nx, ny, sub(p.hw, d.on), low, fallback);
  if (high) poly.clip(negate(nx), negate(ny), add(p.hw, d.on), high, fallback);
  V cov = poly.area();
  if (fallback & valid) {
    alignas(64) float cv[16];
    _mm512_store_ps(cv, cov);
    for (unsigned m = fallback & valid; m; m &= m - 1) {
      const int k = __builtin_ctz(m);
      cv[k] = coverage(t.line[f.qs[i + k]]->geom, f.qx[i + k], f.qy[i + k]);
    }
    cov = _mm512_load_ps(cv);
  }
  const M emit = M(gt(cov, zero) & valid);
  if (emit) emit_fragments(t, p, f.clipped, f.clipped_slot, xi, yi, cov, emit);
}

// Computes the candidates gathered so far and writes their fragments, line
// by line in slot order (the lines' order): within a line, pixels are
// distinct, so its two lists' order between them changes no bit.
template <class Writes>
WIDE uint64_t drain(LineTable& t, Lists& f, const Writes& writes) {
  f.queued = f.open.count = f.clipped.count = 0;
  for (int i = 0; i < f.candidates; i += 16) candidates16(t, f, i);
  for (int i = 0; i < f.queued; i += 16) queued16(t, f, i);
  int i = 0, j = 0;
  for (int slot = 0; slot < t.n; ++slot) {
    for (; i < f.open.count && f.open_slot[i] == slot; ++i) writes.one(f.open, i);
    for (; j < f.clipped.count && f.clipped_slot[j] == slot; ++j) writes.one(f.clipped, j);
  }
  f.candidates = 0;
  t.n = 0;
  return uint64_t(f.open.count + f.clipped.count);
}

// The cache lines of a set-up the kernel reads (all of it but the aliased
// fields). A tile's lines are scattered over its batch's set-ups, which
// outgrow the L2, so each line's first read missed: in a profile of L
// smooth, a sixth of the kernel's samples were on it.
WIDE void prefetch_setup(const LineSetup* l) {
  const char* p = reinterpret_cast<const char*>(l);
  _mm_prefetch(p, _MM_HINT_T0);
  _mm_prefetch(p + 64, _MM_HINT_T0);
  _mm_prefetch(p + 128, _MM_HINT_T0);
  _mm_prefetch(p + sizeof(LineSetup) - 1, _MM_HINT_T0);
}
constexpr int kPrefetchAhead = 4;  // lines

// Lines lines[0..count) in order, clipped to `clip`: each line's candidate
// pixels (its rows' spans) are packed into the pass's list with its slot,
// and a pass is computed when its list or its table is full.
template <class Writes>
uint64_t raster_smooth_wide(const LineSetup* const* lines, int count, const PixelRect& clip, const Writes& write) {
  LineTable t;
  Lists f;
  uint64_t n = 0;
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (int li = 1; li < std::min(count, kPrefetchAhead); ++li) prefetch_setup(lines[li]);
  for (int li = 0; li < count; ++li) {
    if (li + kPrefetchAhead < count) prefetch_setup(lines[li + kPrefetchAhead]);
    const LineSetup& l = *lines[li];
    const PixelRect r = intersect(l.box, clip);
    if (r.empty()) continue;
    if (t.n == kSlots) n += drain(t, f, write);
    __m512i slot = _mm512_set1_epi32(t.add(l));
    for (int py0 = r.y0; py0 <= r.y1; py0 += 16) {
      alignas(64) int lo[16], hi[16];
      for (unsigned rows = row_spans16(l, py0, r, lo, hi); rows; rows &= rows - 1) {
        const int k = __builtin_ctz(rows);
        const __m512i row = _mm512_set1_epi32(py0 + k);
        for (int x = lo[k]; x <= hi[k]; x += 16) {
          if (f.candidates + 16 > kPass) {
            // The rest of this line goes on in the next pass, in a new slot.
            n += drain(t, f, write);
            slot = _mm512_set1_epi32(t.add(l));
          }
          _mm512_storeu_si512(f.cx + f.candidates, _mm512_add_epi32(_mm512_set1_epi32(x), iota));
          _mm512_storeu_si512(f.cy + f.candidates, row);
          _mm512_storeu_si512(f.cs + f.candidates, slot);
          f.candidates += std::min(16, hi[k] - x + 1);
        }
      }
    }
  }
  if (f.candidates) n += drain(t, f, write);
  return n;
}

template <BlendKind BL, DepthKind DP, bool U8>
uint64_t raster_smooth_batch(const LineSetup* const* lines, int count, const PipelineState&, Framebuffer& fb,
                             const PixelRect& clip) {
  if constexpr (U8)
    return raster_smooth_wide(lines, count, clip, ScalarWrites<BL, DP>{fb});
  else
    return raster_smooth_wide(lines, count, clip, FloatWrites<BL, DP>(fb));
}

// One line: a batch of one.
template <BlendKind BL, DepthKind DP, bool U8>
uint64_t raster_smooth_wide(const LineSetup& l, const PipelineState& st, Framebuffer& fb, const PixelRect& clip) {
  const LineSetup* one = &l;
  return raster_smooth_batch<BL, DP, U8>(&one, 1, st, fb, clip);
}

// Aliased lines have their own table (aliased_line_avx512.cpp).
template <size_t I>
constexpr LineRasterFn entry() {
  if constexpr (!line_key_smooth(I))
    return nullptr;
  else
    return &raster_smooth_wide<line_key_blend(I), line_key_depth(I), line_key_u8(I)>;
}

template <size_t I>
constexpr LineBatchFn batch_entry() {
  if constexpr (!line_key_smooth(I))
    return nullptr;
  else
    return &raster_smooth_batch<line_key_blend(I), line_key_depth(I), line_key_u8(I)>;
}

template <size_t... I>
constexpr LineKernels make_table(std::index_sequence<I...>) {
  return {entry<I>()...};
}

template <size_t... I>
constexpr LineBatchKernels make_batch_table(std::index_sequence<I...>) {
  return {batch_entry<I>()...};
}

#undef WIDE

}  // namespace

constinit const LineKernels kWideLineKernels = make_table(std::make_index_sequence<kLineKeys>{});
constinit const LineBatchKernels kWideLineBatchKernels = make_batch_table(std::make_index_sequence<kLineKeys>{});

}  // namespace refsplat::detail

REFSPLAT_TARGET_POP()

#else  // not x86-64: no AVX-512 kernels; every entry empty, so the simd or scalar tier draws (the same bytes)

namespace refsplat::detail {

constinit const LineKernels kWideLineKernels{};
constinit const LineBatchKernels kWideLineBatchKernels{};

}  // namespace refsplat::detail

#endif
