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

REFSPLAT_INLINE float coverage(const SmoothLineGeometry& g, int px, int py) {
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
  if (umin < 0.0f) clip(g.ux, g.uy, -ou);             // (p-start).u >= 0
  if (umax > g.len) clip(-g.ux, -g.uy, ou + g.len);   // (p-start).u <= len
  if (nmin < -g.hw) clip(nx, ny, g.hw - on);          // (p-start).n >= -hw
  if (nmax > g.hw) clip(-nx, -ny, g.hw + on);         // (p-start).n <= hw
  if (n < 3) return 0.0f;
  float twice = 0.0f;
  for (int i = 0; i < n; ++i) {
    const P2 p = in[i], q = in[i + 1 < n ? i + 1 : 0];
    twice += p.x * q.y - q.x * p.y;
  }
  const float area = 0.5f * twice;
  return area > 0.0f ? (area < 1.0f ? area : 1.0f) : 0.0f;
}

REFSPLAT_INLINE float parameter(const SmoothLineGeometry& g, int px, int py) {
  const float cx = (float(px) + 0.5f) - g.x0, cy = (float(py) + 0.5f) - g.y0;
  const float t = (cx * g.ux + cy * g.uy) / g.len;
  return t > 0.0f ? (t < 1.0f ? t : 1.0f) : 0.0f;
}

}  // namespace refsplat::detail
