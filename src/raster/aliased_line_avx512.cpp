// The wide tier's aliased-line kernel (AVX-512 F, BW, DQ, VL; no FMA).
//
// The diamond-exit fragments come from aliased_line_p.h, as on the scalar
// tier (one exact integer step per column). Their colour and depth, a
// division and five interpolations each, are then computed sixteen at a
// time, and the list is written as the smooth kernel writes its fragments
// (line_fragments_avx512_p.h). A line's width-1 fragments are distinct
// pixels, written in the scalar's order. Wide lines (width > 1) take the
// scalar fast kernel.
//
// Every lane performs the scalar operations of the colour parameter,
// line_color() and line_depth() in the same order, so the fragments are the
// reference's bit for bit (raster_paths_test, line_test).
#include <cstdint>
#include <utility>

#include "raster/aliased_line_p.h"
#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/simd_target_p.h"
#include "raster/tile_raster_p.h"

#if defined(__x86_64__)

#include "raster/avx512_p.h"

REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)

#include "raster/polygon16_avx512_p.h"  // the lane operations
#include "raster/line_fragments_avx512_p.h"

namespace refsplat::detail {

namespace {

// The colour parameter t = clamp01((c - v0) . d / |d|^2) of the first
// f.count fragments (pixel centres c), and their colour and depth. Every
// entry is a fragment, so the groups are stored whole (the last group's
// spare lanes are never read).
WIDE void colour_fragments(Fragments& f, const LineSetup& l) {
  const V one = set1(1.0f), zero = _mm512_setzero_ps(), half = set1(0.5f);
  const V x0 = set1(l.x0), y0 = set1(l.y0), dx = set1(l.dx), dy = set1(l.dy), len2 = set1(l.len2);
  const bool has_length = l.len2 > 0.0f;
  for (int i = 0; i < f.count; i += 16) {
    V t = zero;
    if (has_length) {
      const V cx = sub(add(_mm512_cvtepi32_ps(_mm512_load_si512(f.fx + i)), half), x0);
      const V cy = sub(add(_mm512_cvtepi32_ps(_mm512_load_si512(f.fy + i)), half), y0);
      t = div(add(mul(cx, dx), mul(cy, dy)), len2);
      t = clamp01_w(t);
    }
    const LaneColours c = line_colours(l, t, one);
    _mm512_store_ps(f.fr + i, c.r);
    _mm512_store_ps(f.fg + i, c.g);
    _mm512_store_ps(f.fb + i, c.b);
    _mm512_store_ps(f.fa + i, c.a);
    _mm512_store_ps(f.fz + i, c.z);
  }
}

template <class Writes>
uint64_t raster_aliased_wide(const LineSetup& l, const PixelRect& r, const Writes& write) {
  const bool xm = l.x_major;
  const int minor_lo = xm ? r.y0 : r.x0, minor_hi = xm ? r.y1 : r.x1;
  Fragments f;
  uint64_t total = 0;
  const auto flush = [&] {
    _mm512_storeu_si512(f.fx + f.count, _mm512_setzero_si512());  // the last group's spare lanes
    _mm512_storeu_si512(f.fy + f.count, _mm512_setzero_si512());
    colour_fragments(f, l);
    write(f);
    total += uint64_t(f.count);
    f.count = 0;
  };
  aliased::fragments<true>(l, xm ? r.x0 : r.y0, xm ? r.x1 : r.y1, [&](int64_t i, int64_t j) {
    if (j < minor_lo || j > minor_hi) return;
    f.fx[f.count] = int(xm ? i : j);
    f.fy[f.count] = int(xm ? j : i);
    if (++f.count == kPass) flush();
  });
  if (f.count) flush();
  return total;
}

template <size_t I>
uint64_t raster_aliased_wide(const LineSetup& l, const PipelineState& st, Framebuffer& fb, const PixelRect& clip) {
  constexpr BlendKind BL = line_key_blend(I);
  constexpr DepthKind DP = line_key_depth(I);
  if (l.width != 1) return kScalarLineKernels[I](l, st, fb, clip);
  const PixelRect r = intersect(l.box, clip);
  if (r.empty()) return 0;
  if constexpr (line_key_u8(I))
    return raster_aliased_wide(l, r, ScalarWrites<BL, DP>{fb});
  else
    return raster_aliased_wide(l, r, FloatWrites<BL, DP>(fb));
}

template <size_t... I>
constexpr LineKernels make_table(std::index_sequence<I...>) {
  // Smooth lines' entries are smooth_line_avx512.cpp's.
  return {(line_key_smooth(I) ? nullptr : &raster_aliased_wide<I>)...};
}

#undef WIDE

}  // namespace

constinit const LineKernels kWideAliasedLineKernels = make_table(std::make_index_sequence<kLineKeys>{});

}  // namespace refsplat::detail

REFSPLAT_TARGET_POP()

#else  // not x86-64: no AVX-512 kernels

namespace refsplat::detail {

constinit const LineKernels kWideAliasedLineKernels{};

}  // namespace refsplat::detail

#endif
