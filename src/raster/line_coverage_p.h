// Smooth-line coverage arithmetic (private header), inline so the raster
// loops can use it without calls; line_coverage.cpp exposes it publicly.
#pragma once

#include <cmath>

#include "raster/line_coverage.h"

#ifndef REFSPLAT_INLINE
#define REFSPLAT_INLINE inline __attribute__((always_inline))
#endif

namespace refsplat::detail {


// Area of {p in [0,1]^2 : p . n <= c} for a unit vector n: the integral of a
// trapezoid (the projection of the square onto n), a piecewise quadratic.
REFSPLAT_INLINE float square_cdf(float nx, float ny, float c) {
  const float ax = std::fabs(nx), ay = std::fabs(ny);
  float a = ax < ay ? ax : ay;  // the short leg of the trapezoid
  const float b = ax < ay ? ay : ax;
  const float lo = (nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f);
  const float v = c - lo;
  if (a < 1e-6f) a = 0.0f;  // an axis-aligned slab; the error is below a / 2
  const float total = a + b;
  if (v <= 0.0f) return 0.0f;
  if (v >= total) return 1.0f;
  if (v < a) return (v * v) / (2.0f * a * b);
  if (v <= b) return (v - 0.5f * a) / b;
  const float r = total - v;
  return 1.0f - (r * r) / (2.0f * a * b);
}

struct P2 {
  float x, y;
};

// Keeps the part of polygon in[0..n) where d(p) = p.x*kx + p.y*ky + k0 >= 0.
REFSPLAT_INLINE int clip_half_plane(const P2* in, int n, P2* out, float kx, float ky, float k0) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const P2 a = in[i], b = in[i + 1 < n ? i + 1 : 0];
    const float da = a.x * kx + a.y * ky + k0;
    const float db = b.x * kx + b.y * ky + k0;
    if (da >= 0.0f) out[m++] = a;
    if ((da >= 0.0f) != (db >= 0.0f)) {
      const float t = da / (da - db);
      out[m++] = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    }
  }
  return m;
}

// The area of the polygon p[0..n) (the shoelace sum from p[0]), clamped to
// [0, 1]; 0 for fewer than three vertices.
REFSPLAT_INLINE float clipped_polygon_area(const P2* p, int n) {
  if (n < 3) return 0.0f;
  float twice = 0.0f;
  for (int i = 0; i < n; ++i) {
    const P2 a = p[i], b = p[i + 1 < n ? i + 1 : 0];
    twice += a.x * b.y - b.x * a.y;
  }
  const float area = 0.5f * twice;
  return area > 0.0f ? (area < 1.0f ? area : 1.0f) : 0.0f;
}

// The pixel square clipped by the half-planes the rectangle's sides and ends
// put across it: s and e are the start's and the end's offsets along u from
// the pixel's corner, on the start's offset along n (all small where they
// are used), ku / kn the ranges of the corners' projections.
REFSPLAT_INLINE float clipped_area(const SmoothLineGeometry& g, float nx, float ny, float s, float e, float on, bool clip_start,
                                   bool clip_end, bool clip_low, bool clip_high) {
  P2 a[12] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, b[12];
  P2* in = a;
  P2* out = b;
  int n = 4;
  auto clip = [&](float kx, float ky, float k0) {
    n = clip_half_plane(in, n, out, kx, ky, k0);
    P2* t = in;
    in = out;
    out = t;
  };
  if (clip_start) clip(g.ux, g.uy, -s);  // (p-start).u >= 0
  if (clip_end) clip(-g.ux, -g.uy, e);   // (p-start).u <= len
  if (clip_low) clip(nx, ny, g.hw - on);  // (p-start).n >= -hw
  if (clip_high) clip(-nx, -ny, g.hw + on);  // (p-start).n <= hw
  return clipped_polygon_area(in, n);
}

// coverage() of a long line: the start's offsets from the pixel's corner,
// along u and n, and the end's along u, in double, then rounded to float
// where they are small, so no error grows with the line's length.
REFSPLAT_INLINE float coverage_precise(const SmoothLineGeometry& g, int px, int py) {
  const double ox = double(g.x0) - px, oy = double(g.y0) - py;
  const double ou_d = ox * g.ux_d + oy * g.uy_d;
  const float s = float(ou_d), e = float(ou_d + g.len_d), on = float(oy * g.ux_d - ox * g.uy_d);
  const float nx = -g.uy, ny = g.ux;
  const float kumin = (g.ux < 0.0f ? g.ux : 0.0f) + (g.uy < 0.0f ? g.uy : 0.0f);
  const float kumax = (g.ux > 0.0f ? g.ux : 0.0f) + (g.uy > 0.0f ? g.uy : 0.0f);
  const float nmin = (nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f) - on;
  const float nmax = (nx > 0.0f ? nx : 0.0f) + (ny > 0.0f ? ny : 0.0f) - on;
  // (p - start).u over the square is [kumin - s, kumax - s]; against [0, len]
  // that is kumin, kumax against s and e.
  if (kumax <= s || kumin >= e || nmax <= -g.hw || nmin >= g.hw) return 0.0f;
  if (kumin >= s && kumax <= e) {
    const float area = square_cdf(nx, ny, on + g.hw) - square_cdf(nx, ny, on - g.hw);
    return area > 0.0f ? area : 0.0f;
  }
  return clipped_area(g, nx, ny, s, e, on, kumin < s, kumax > e, nmin < -g.hw, nmax > g.hw);
}

REFSPLAT_INLINE float coverage(const SmoothLineGeometry& g, int px, int py) {
  if (g.precise) return coverage_precise(g, px, py);
  // Start point relative to the pixel's lower-left corner.
  const float ox = g.x0 - float(px), oy = g.y0 - float(py);
  const float ou = ox * g.ux + oy * g.uy;  // start's projection on u
  const float on = oy * g.ux - ox * g.uy;  // start's projection on n = (-uy, ux)
  const float nx = -g.uy, ny = g.ux;
  // Ranges of (p - start) . u and (p - start) . n over the square's corners.
  const float umin = (g.ux < 0.0f ? g.ux : 0.0f) + (g.uy < 0.0f ? g.uy : 0.0f) - ou;
  const float umax = (g.ux > 0.0f ? g.ux : 0.0f) + (g.uy > 0.0f ? g.uy : 0.0f) - ou;
  const float nmin = (nx < 0.0f ? nx : 0.0f) + (ny < 0.0f ? ny : 0.0f) - on;
  const float nmax = (nx > 0.0f ? nx : 0.0f) + (ny > 0.0f ? ny : 0.0f) - on;
  if (umax <= 0.0f || umin >= g.len || nmax <= -g.hw || nmin >= g.hw) return 0.0f;
  if (umin >= 0.0f && umax <= g.len) {
    // The square lies between the end lines: only the long sides cut it.
    const float area = square_cdf(nx, ny, on + g.hw) - square_cdf(nx, ny, on - g.hw);
    return area > 0.0f ? area : 0.0f;
  }
  // An end of the rectangle crosses the square: clip the square by the
  // half-planes that cut it.
  return clipped_area(g, nx, ny, ou, ou + g.len, on, umin < 0.0f, umax > g.len, nmin < -g.hw, nmax > g.hw);
}

REFSPLAT_INLINE float parameter(const SmoothLineGeometry& g, int px, int py) {
  const float cx = (float(px) + 0.5f) - g.x0, cy = (float(py) + 0.5f) - g.y0;
  const float t = (cx * g.ux + cy * g.uy) / g.len;
  return t > 0.0f ? (t < 1.0f ? t : 1.0f) : 0.0f;
}

}  // namespace refsplat::detail
