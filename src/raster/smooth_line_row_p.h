// One row of a smooth line's fragments, computed in bulk (private header):
// the AVX2 row kernel (smooth_line_avx2.cpp) fills it eight pixels at a
// time, and the fast line paths write it out in order. Each fragment is
// what raster_smooth_line() computes for that pixel, bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "raster/fragment_classes_p.h"
#include "raster/setup_p.h"
#include "raster/tile_raster_p.h"

#ifndef REFSPLAT_INLINE
#define REFSPLAT_INLINE inline __attribute__((always_inline))
#endif

namespace refsplat::detail {

REFSPLAT_INLINE float min2(float a, float b) { return b < a ? b : a; }
REFSPLAT_INLINE float max2(float a, float b) { return b > a ? b : a; }

// x range of the line's rectangle (corners from setup) within the row band
// [py, py + 1].
REFSPLAT_INLINE bool smooth_row_range(const LineSetup& l, int py, int& lo, int& hi) {
  const float* cx = l.corner_x;
  const float* cy = l.corner_y;
  const float b0 = float(py), b1 = float(py) + 1.0f;
  float xmin = 3.0e38f, xmax = -3.0e38f;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    if (cy[i] >= b0 && cy[i] <= b1) {
      xmin = min2(xmin, cx[i]);
      xmax = max2(xmax, cx[i]);
    }
    const float ylo = min2(cy[i], cy[j]), yhi = max2(cy[i], cy[j]);
    if (b0 > ylo && b0 < yhi) {
      const float x = cx[i] + (b0 - cy[i]) * l.edge_slope[i];
      xmin = min2(xmin, x);
      xmax = max2(xmax, x);
    }
    if (b1 > ylo && b1 < yhi) {
      const float x = cx[i] + (b1 - cy[i]) * l.edge_slope[i];
      xmin = min2(xmin, x);
      xmax = max2(xmax, x);
    }
  }
  // An edge a denormal apart in y has a slope that overflows, and x turns
  // infinite or NaN (found by the DrawList fuzzer: int(-inf) is undefined).
  // The line's pixels lie in its box anyway: keep the span inside it, which
  // changes nothing for any other line (coverage is exact per pixel).
  const float bx0 = float(l.box.x0) - 1.0f, bx1 = float(l.box.x1) + 1.0f;
  if (!(xmin >= bx0)) xmin = bx0;
  if (!(xmax <= bx1)) xmax = bx1;
  if (xmin > xmax) return false;
  // A little slack, growing with |x| as the corners' float rounding does:
  // coverage is computed exactly, so extra pixels cost only time.
  const float slack = 1e-3f + 1e-6f * max2(std::fabs(xmin), std::fabs(xmax));
  lo = int(std::floor(xmin - slack));
  hi = int(std::floor(xmax + slack));
  return true;
}

// The pixels of row py the line may cover, clipped to r; false when none.
REFSPLAT_INLINE bool smooth_row_span(const LineSetup& l, int py, const PixelRect& r, int& lo, int& hi) {
  if (!smooth_row_range(l, py, lo, hi)) return false;
  if (lo < r.x0) lo = r.x0;
  if (hi > r.x1) hi = r.x1;
  return lo <= hi;
}

constexpr int kSmoothRowChunk = 64;  // pixels per call, a multiple of 8

struct SmoothRowFragments {
  int n = 0;                   // fragments with coverage > 0, left to right
  int x[kSmoothRowChunk];
  float r[kSmoothRowChunk], g[kSmoothRowChunk], b[kSmoothRowChunk], a[kSmoothRowChunk];
  float z[kSmoothRowChunk];
};

// Fragments of pixels lo..hi (hi - lo < kSmoothRowChunk) of row py.
using SmoothRowFn = void (*)(const LineSetup& l, int py, int lo, int hi, SmoothRowFragments& out);

// raster_smooth_line() with a row kernel computing the fragments in bulk;
// the same fragments, written in the same order.
template <class Write>
REFSPLAT_INLINE uint64_t raster_smooth_line_rows(const LineSetup& l, const PixelRect& r, SmoothRowFn row, Write&& write) {
  uint64_t n = 0;
  SmoothRowFragments f;
  for (int py = r.y0; py <= r.y1; ++py) {
    int lo, hi;
    if (!smooth_row_span(l, py, r, lo, hi)) continue;
    for (int x = lo; x <= hi; x += kSmoothRowChunk) {
      row(l, py, x, std::min(hi, x + kSmoothRowChunk - 1), f);
      for (int i = 0; i < f.n; ++i) {
        const float c[4] = {f.r[i], f.g[i], f.b[i], f.a[i]};
        write(f.x[i], py, c, f.z[i]);
      }
      n += uint64_t(f.n);
    }
  }
  return n;
}

}  // namespace refsplat::detail
