// Aliased lines: which pixels the diamond-exit rule (GL 1.5 3.4.1) gives a
// segment (private header). The raster loops of every tier enumerate a
// line's width-1 fragments here and then compute their colour and depth
// and replicate them in the minor direction themselves.
//
// The segment runs from A to B in 1/2048-pixel units (LineSetup::ax..by,
// with GL's endpoint perturbation built in, so an end never lies on a
// diamond's boundary). A pixel's fragment is produced when the segment
// meets the pixel's open diamond |x - cx| + |y - cy| < 1/2, unless B lies
// inside it (the segment's last fragment belongs to the next segment).
// Both tests are exact, in int64.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "raster/setup_p.h"

namespace refsplat::detail {

namespace aliased {

constexpr int64_t kUnit = 2048;  // 1/2048-pixel units of LineSetup::ax..by
constexpr int64_t kHalf = 1024;  // the diamond's half-diagonal

inline int64_t floor_div(int64_t n, int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }

// Does the segment A->B meet the open diamond |x - cx| + |y - cy| < h?
// |u| + |v| is convex along the segment, so its minimum is at an end or where
// u or v changes sign; each candidate t = n / d is tested exactly in int64.
inline bool segment_meets_diamond(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy) {
  const int64_t u0 = ax - cx, v0 = ay - cy, du = bx - ax, dv = by - ay;
  auto below = [&](int64_t n, int64_t d) { return std::llabs(u0 * d + n * du) + std::llabs(v0 * d + n * dv) < kHalf * d; };
  if (below(0, 1) || below(1, 1)) return true;
  auto crossing = [&](int64_t n, int64_t d) {
    if (d == 0) return false;
    if (d < 0) {
      n = -n;
      d = -d;
    }
    return n > 0 && n < d && below(n, d);
  };
  return crossing(-u0, du) || crossing(-v0, dv);
}

// The minor candidates of a column whose segment piece spans minor
// coordinates [ymin, ymax] (1/2048 units, in double). A diamond's points lie
// strictly inside its pixel, so only rows j with jU < ymax and (j+1)U > ymin
// can be met: j in [floor(ymin/U), ceil(ymax/U) - 1]. The fast paths take
// that range widened by one unit for the doubles' rounding (window
// coordinates below 32768 pixels are below 2^26 units and the slope is at
// most about 1 in size, so their error stays below 2^-20 units); the reference keeps
// the original range padded by a whole row on each side. The exact test then
// decides, so both give the same fragments, and the tiers' comparisons
// (RasterPaths.*, Determinism.*) check the narrow range against the wide.
template <bool kNarrow>
inline void minor_candidates(double ymin, double ymax, int64_t& j0, int64_t& j1) {
  if constexpr (kNarrow) {
    j0 = floor_div(int64_t(std::floor(ymin)) - 1, kUnit);
    j1 = floor_div(int64_t(std::ceil(ymax)) + 1 + kUnit - 1, kUnit) - 1;
  } else {
    j0 = floor_div(int64_t(std::floor(ymin)), kUnit) - 1;
    j1 = floor_div(int64_t(std::ceil(ymax)), kUnit) + 1;
  }
}

// The segment's fragments in the columns i0..i1 (major coordinate, pixels),
// in order: the exact test on every minor candidate of every column.
template <bool kNarrow, class Emit>
inline void columns_by_test(int64_t am, int64_t an, int64_t bm, int64_t bn, int64_t i0, int64_t i1, Emit& emit) {
  const int64_t mmin = std::min(am, bm), mmax = std::max(am, bm);
  const double slope = bm != am ? double(bn - an) / double(bm - am) : 0.0;
  for (int64_t i = i0; i <= i1; ++i) {
    // Minor-coordinate range of the segment across this column. A segment
    // snapped to no major extent is within a step of 1/256 pixel in the
    // minor too; it can meet no diamond beyond A's rows but B's own, which
    // is excluded, so an is its range.
    const double m0 = double(std::max(mmin, i * kUnit)), m1 = double(std::min(mmax, (i + 1) * kUnit));
    const double y0 = double(an) + (m0 - double(am)) * slope, y1 = double(an) + (m1 - double(am)) * slope;
    int64_t j0, j1;
    minor_candidates<kNarrow>(std::min(y0, y1), std::max(y0, y1), j0, j1);
    for (int64_t j = j0; j <= j1; ++j) {
      const int64_t cm = i * kUnit + kHalf, cn = j * kUnit + kHalf;
      if (!segment_meets_diamond(am, an, bm, bn, cm, cn)) continue;
      if (std::llabs(bm - cm) + std::llabs(bn - cn) < kHalf) continue;  // the end point's own fragment
      emit(i, j);
    }
  }
}

// The fragments of the columns i0..i1 for |bn - an| <= |bm - am| (a slope
// s with |s| <= 1), at most one per column. Along the segment's line,
// |u| + |v| from a diamond's centre is smallest at u = 0, the column's
// centre, and grows (or stays) away from it in both directions. So:
// - where the segment reaches the column's centre, it meets the diamond of
//   the row of its line's minor coordinate y* there, unless y* is a row
//   boundary (|v| = 1/2 is not inside the open diamond), and no other;
// - where it ends before the centre, its nearest point to the diamond's is
//   that end: the column's fragment is the end's own pixel's, if the end
//   lies inside its diamond;
// and either is dropped when B lies inside the diamond (the end point's own
// fragment). y* * D, with D = |bm - am|, is an integer N; its row and its
// remainder modulo U * D step by U * (bn - an) * sign(bm - am) per column,
// exactly (Bresenham's algorithm, with the diamond's tie).
template <class Emit>
inline void columns_stepped(int64_t am, int64_t an, int64_t bm, int64_t bn, int64_t i0, int64_t i1, Emit& emit) {
  const int64_t mmin = std::min(am, bm), mmax = std::max(am, bm);
  const int64_t dm = bm - am, d = std::llabs(dm), ud = kUnit * d;
  const int64_t s = dm > 0 ? bn - an : an - bn;
  // |an| < 2^27 and d, |s|, |i0 U - am| < 2^28 (window coordinates below
  // 32768 pixels): N stays below 2^56.
  const int64_t n0 = an * d + (i0 * kUnit + kHalf - am) * s;
  int64_t q = floor_div(n0, ud), rem = n0 - q * ud;
  const int64_t step = kUnit * s;
  for (int64_t i = i0; i <= i1; ++i) {
    const int64_t cm = i * kUnit + kHalf;
    int64_t j = q;
    bool hit = rem != 0;
    if (cm < mmin || cm > mmax) {
      const int64_t em = cm < mmin ? mmin : mmax, en = em == am ? an : bn;
      j = floor_div(en, kUnit);
      hit = std::llabs(em - cm) + std::llabs(en - (j * kUnit + kHalf)) < kHalf;
    }
    if (hit && std::llabs(bm - cm) + std::llabs(bn - (j * kUnit + kHalf)) >= kHalf) emit(i, j);
    rem += step;
    if (rem >= ud) {
      rem -= ud;
      ++q;
    } else if (rem < 0) {
      rem += ud;
      --q;
    }
  }
}

// Every width-1 fragment of the segment within the major range
// [major_lo, major_hi], as emit(i, j) in (major, minor) pixel coordinates,
// column by column. The reference (kFast false) tests every minor candidate
// of every column; the fast tiers step through the columns, but for a line
// snapped steeper than its major direction. Both give the same fragments in
// the same order (raster_paths_test, line_test).
template <bool kFast, class Emit>
inline void fragments(const LineSetup& l, int major_lo, int major_hi, Emit&& emit) {
  const bool xm = l.x_major;
  const int64_t am = xm ? l.ax : l.ay, an = xm ? l.ay : l.ax;
  const int64_t bm = xm ? l.bx : l.by, bn = xm ? l.by : l.bx;
  if (am == bm && an == bn) return;  // a zero-length line produces nothing
  const int64_t mmin = std::min(am, bm), mmax = std::max(am, bm);
  int64_t i0 = floor_div(mmin, kUnit), i1 = floor_div(mmax + kUnit - 1, kUnit) - 1;
  if (i0 < major_lo) i0 = major_lo;
  if (i1 > major_hi) i1 = major_hi;
  if (i0 > i1) return;
  if constexpr (kFast) {
    if (std::llabs(bn - an) <= std::llabs(bm - am)) return columns_stepped(am, an, bm, bn, i0, i1, emit);
  }
  columns_by_test<kFast>(am, an, bm, bn, i0, i1, emit);
}

}  // namespace aliased

}  // namespace refsplat::detail
