// Lines: smooth lines by exact area coverage (GL 1.5 3.4.2), aliased lines
// by the diamond-exit rule (3.4.1, aliased_line_p.h), wide aliased lines by
// replicating fragments in the minor direction; and points.
//
// The raster loops are templates over the fragment writer: the reference
// instantiation calls fragment_ops() with the run-time state, the fast ones
// write_fragment<B, D>() with the state folded in. Coverage, colour and depth
// are computed by the same code in both, so they agree bit for bit.
#include <algorithm>
#include <cmath>
#include <utility>

#include "raster/aliased_line_p.h"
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

// The diamond-exit fragments (aliased_line_p.h), each replicated over the
// line's width in the minor direction.
template <bool kFast, class Write>
uint64_t raster_aliased_line(const LineSetup& l, const PixelRect& r, Write&& write) {
  const bool xm = l.x_major;
  const int minor_lo = xm ? r.y0 : r.x0, minor_hi = xm ? r.y1 : r.x1;
  uint64_t n = 0;
  aliased::fragments<kFast>(l, xm ? r.x0 : r.y0, xm ? r.x1 : r.y1, [&](int64_t i, int64_t j) {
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
  });
  return n;
}

template <bool kFast, class Write>
uint64_t raster_line_with(const LineSetup& l, const PixelRect& clip, Write&& write) {
  const PixelRect r = intersect(l.box, clip);
  if (r.empty()) return 0;
  return l.smooth ? raster_smooth_line(l, r, write) : raster_aliased_line<kFast>(l, r, write);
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
