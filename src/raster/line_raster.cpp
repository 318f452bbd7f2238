// Lines: smooth lines by exact area coverage (GL 1.5 3.4.2), aliased lines
// by the diamond-exit rule (3.4.1), wide aliased lines by replicating
// fragments in the minor direction; and points.
//
// The raster loops are templates over the fragment writer: the reference
// instantiation calls fragment_ops() with the run-time state, the fast ones
// write_fragment<B, D>() with the state folded in. Coverage, colour and depth
// are computed by the same code in both, so they agree bit for bit.
#include <algorithm>
#include <cmath>
#include <utility>

#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/line_coverage_p.h"
#include "raster/smooth_line_row_p.h"
#include "raster/tile_raster_p.h"

namespace refsplat::detail {

namespace {

REFSPLAT_INLINE void line_color(const LineSetup& l, float t, float c[4]) {
  for (int k = 0; k < 4; ++k) c[k] = clamp01(l.c0[k] * (1.0f - t) + l.c1[k] * t);
}

REFSPLAT_INLINE float line_depth(const LineSetup& l, float t) { return clamp01(l.z0 * (1.0f - t) + l.z1 * t); }

template <class Write>
REFSPLAT_INLINE uint64_t raster_smooth_line(const LineSetup& l, const PixelRect& r, Write&& write) {
  uint64_t n = 0;
  for (int py = r.y0; py <= r.y1; ++py) {
    int lo, hi;
    if (!smooth_row_span(l, py, r, lo, hi)) continue;
    for (int px = lo; px <= hi; ++px) {
      const float cov = coverage(l.geom, px, py);
      if (!(cov > 0.0f)) continue;
      const float t = parameter(l.geom, px, py);
      float c[4];
      line_color(l, t, c);
      c[3] = c[3] * cov;
      write(px, py, c, line_depth(l, t));
      ++n;
    }
  }
  return n;
}

int64_t floor_div(int64_t n, int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }

constexpr int64_t kUnit = 2048;  // 1/2048-pixel units of LineSetup::ax..by
constexpr int64_t kHalf = 1024;  // the diamond's half-diagonal

// Does the segment A->B meet the open diamond |x - cx| + |y - cy| < h?
// |u| + |v| is convex along the segment, so its minimum is at an end or where
// u or v changes sign; each candidate t = n / d is tested exactly in int64.
bool segment_meets_diamond(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy) {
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
REFSPLAT_INLINE void minor_candidates(double ymin, double ymax, int64_t& j0, int64_t& j1) {
  if constexpr (kNarrow) {
    j0 = floor_div(int64_t(std::floor(ymin)) - 1, kUnit);
    j1 = floor_div(int64_t(std::ceil(ymax)) + 1 + kUnit - 1, kUnit) - 1;
  } else {
    j0 = floor_div(int64_t(std::floor(ymin)), kUnit) - 1;
    j1 = floor_div(int64_t(std::ceil(ymax)), kUnit) + 1;
  }
}

template <bool kNarrow, class Write>
uint64_t raster_aliased_line(const LineSetup& l, const PixelRect& r, Write&& write) {
  if (l.ax == l.bx && l.ay == l.by) return 0;  // a zero-length line produces nothing
  // Work in (major, minor) coordinates so one loop serves both orientations.
  const bool xm = l.x_major;
  const int64_t am = xm ? l.ax : l.ay, an = xm ? l.ay : l.ax;
  const int64_t bm = xm ? l.bx : l.by, bn = xm ? l.by : l.bx;
  const int major_lo = xm ? r.x0 : r.y0, major_hi = xm ? r.x1 : r.y1;
  const int minor_lo = xm ? r.y0 : r.x0, minor_hi = xm ? r.y1 : r.x1;
  const int64_t mmin = std::min(am, bm), mmax = std::max(am, bm);
  int64_t i0 = floor_div(mmin, kUnit), i1 = floor_div(mmax + kUnit - 1, kUnit) - 1;
  if (i0 < major_lo) i0 = major_lo;
  if (i1 > major_hi) i1 = major_hi;
  const double slope = bm != am ? double(bn - an) / double(bm - am) : 0.0;
  uint64_t n = 0;
  for (int64_t i = i0; i <= i1; ++i) {
    // Minor-coordinate range of the segment across this column.
    const double m0 = double(std::max(mmin, i * kUnit)), m1 = double(std::min(mmax, (i + 1) * kUnit));
    const double y0 = double(an) + (m0 - double(am)) * slope, y1 = double(an) + (m1 - double(am)) * slope;
    int64_t j0, j1;
    minor_candidates<kNarrow>(std::min(y0, y1), std::max(y0, y1), j0, j1);
    for (int64_t j = j0; j <= j1; ++j) {
      const int64_t cm = i * kUnit + kHalf, cn = j * kUnit + kHalf;
      if (!segment_meets_diamond(am, an, bm, bn, cm, cn)) continue;
      if (std::llabs(bm - cm) + std::llabs(bn - cn) < kHalf) continue;  // the end point's own fragment
      // Colour and depth from the width-1 fragment's centre.
      const int fx = int(xm ? i : j), fy = int(xm ? j : i);
      const float ccx = (float(fx) + 0.5f) - l.x0, ccy = (float(fy) + 0.5f) - l.y0;
      float t = l.len2 > 0.0f ? (ccx * l.dx + ccy * l.dy) / l.len2 : 0.0f;
      t = clamp01(t);
      float base[4];
      line_color(l, t, base);
      const float z = line_depth(l, t);
      for (int k = 0; k < l.width; ++k) {
        const int64_t mn = j + k;
        if (mn < minor_lo || mn > minor_hi) continue;
        const float c[4] = {base[0], base[1], base[2], base[3]};
        write(xm ? int(i) : int(mn), xm ? int(mn) : int(i), c, z);
        ++n;
      }
    }
  }
  return n;
}

template <bool kNarrow, class Write>
uint64_t raster_line_with(const LineSetup& l, const PixelRect& clip, Write&& write) {
  const PixelRect r = intersect(l.box, clip);
  if (r.empty()) return 0;
  return l.smooth ? raster_smooth_line(l, r, write) : raster_aliased_line<kNarrow>(l, r, write);
}

template <BlendKind BK, DepthKind DK>
uint64_t raster_line_fast(const LineSetup& l, const PipelineState&, Framebuffer& fb, const PixelRect& clip) {
  return raster_line_with<true>(l, clip,
                                [&](int x, int y, const float c[4], float z) { write_fragment<BK, DK>(fb, x, y, c, z); });
}

template <size_t... I>
constexpr LineKernels make_table(std::index_sequence<I...>) {
  // raster_line_fast draws smooth and aliased lines into either format.
  return {&raster_line_fast<line_key_blend(I), line_key_depth(I)>...};
}

}  // namespace

uint64_t raster_line(const LineSetup& l, const PipelineState& st, Framebuffer& fb, const PixelRect& clip) {
  return raster_line_with<false>(l, clip, [&](int x, int y, const float c[4], float z) {
    float cc[4] = {c[0], c[1], c[2], c[3]};
    fragment_ops(st, fb, x, y, cc, z);
  });
}

constinit const LineKernels kScalarLineKernels = make_table(std::make_index_sequence<kLineKeys>{});

uint64_t raster_point(const PointSetup& p, const PipelineState& st, Framebuffer& fb, const PixelRect& clip) {
  const PixelRect r = intersect(p.box, clip);
  uint64_t n = 0;
  for (int y = r.y0; y <= r.y1; ++y)
    for (int x = r.x0; x <= r.x1; ++x) {
      float c[4];
      for (int k = 0; k < 4; ++k) c[k] = clamp01(p.c[k]);
      fragment_ops(st, fb, x, y, c, clamp01(p.z));
      ++n;
    }
  return n;
}

}  // namespace refsplat::detail
