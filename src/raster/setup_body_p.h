// Primitive setup: snapping, edge functions, attribute planes, bounds
// (private header). The bodies of the setup functions, with internal
// linkage, compiled once per instruction set: setup.cpp for the baseline,
// setup_avx2.cpp inside an AVX2 target region (simd_target_p.h). The source
// is the one below either way and contraction is off, so both copies do the
// same IEEE operations and give the same bits; the AVX2 copy's floor and
// nearbyint are single instructions instead of SSE2 sequences and calls.
// Include it after every other header, as the last include of its file.
#pragma once

#include <algorithm>
#include <cmath>

#include "raster/setup_p.h"

namespace refsplat::detail {
namespace {  // NOLINT: one copy per including file, compiled for its ISA


bool finite_xy(float x, float y) { return std::fabs(x) < kMaxCoord && std::fabs(y) < kMaxCoord; }

int64_t snap(float v) { return int64_t(std::nearbyint(double(v) * kSubpixelOne)); }

// The pixels whose centres (p + 1/2) lie in the fixed-point interval [lo, hi].
void centre_range(int64_t lo, int64_t hi, int& p0, int& p1) {
  const int64_t half = kSubpixelOne / 2;
  auto floor_div = [](int64_t n, int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); };
  p0 = int(-floor_div(-(lo - half), kSubpixelOne));  // ceil
  p1 = int(floor_div(hi - half, kSubpixelOne));
}

PixelRect clip_rect(PixelRect r, int w, int h) {
  if (r.x0 < 0) r.x0 = 0;
  if (r.y0 < 0) r.y0 = 0;
  if (r.x1 > w - 1) r.x1 = w - 1;
  if (r.y1 > h - 1) r.y1 = h - 1;
  return r;
}

// Plane through three (x, y, a) points, relative to point 0; double inside.
Plane make_plane(const double x[3], const double y[3], double a0, double a1, double a2, double det) {
  Plane p;
  p.c = float(a0);
  const double d1 = a1 - a0, d2 = a2 - a0;
  const double ex1 = x[1] - x[0], ey1 = y[1] - y[0], ex2 = x[2] - x[0], ey2 = y[2] - y[0];
  p.dx = float((d1 * ey2 - d2 * ey1) / det);
  p.dy = float((d2 * ex1 - d1 * ex2) / det);
  return p;
}

Plane constant_plane(float v) { return Plane{v, 0.0f, 0.0f}; }

// GL clamps each vertex colour to [0, 1] before interpolation (GL 1.5
// 2.14.6: "the colour ... is clamped"); a NaN (which the DrawList reader
// refuses) becomes 0.
float vertex_color(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

bool setup_triangle_body(const Vertex* const v[3], const Vertex& provoking, const PipelineState& st, const Texture* tex,
                    int fb_width, int fb_height, uint32_t state, TriangleSetup& t) {
  for (int i = 0; i < 3; ++i) {
    if (!finite_xy(v[i]->x, v[i]->y) || !(v[i]->q > 0.0f && v[i]->q < 3.0e38f) || !std::isfinite(v[i]->z))
      return false;
  }
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = snap(v[i]->x);
    Y[i] = snap(v[i]->y);
  }
  const int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area2 == 0) return false;

  // Edge functions on a counter-clockwise order (y up): interior on the left.
  int order[3] = {0, 1, 2};
  if (area2 < 0) std::swap(order[1], order[2]);
  for (int e = 0; e < 3; ++e) {
    const int a = order[e], b = order[(e + 1) % 3];
    const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    const int64_t half = kSubpixelOne / 2;
    t.ea[e] = -dy * kSubpixelOne;
    t.eb[e] = dx * kSubpixelOne;
    t.ec[e] = dx * (half - Y[a]) - dy * (half - X[a]);
    // Tie rule: a centre exactly on an edge belongs to the triangle when the
    // edge is a left edge (going down) or a top edge (horizontal, going left).
    const bool owns = dy < 0 || (dy == 0 && dx < 0);
    if (!owns) t.ec[e] -= 1;
  }

  int64_t xmin = std::min({X[0], X[1], X[2]}), xmax = std::max({X[0], X[1], X[2]});
  int64_t ymin = std::min({Y[0], Y[1], Y[2]}), ymax = std::max({Y[0], Y[1], Y[2]});
  PixelRect box;
  centre_range(xmin, xmax, box.x0, box.x1);
  centre_range(ymin, ymax, box.y0, box.y1);
  t.box = clip_rect(box, fb_width, fb_height);
  if (t.box.empty()) return false;

  double x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = double(X[i]) / kSubpixelOne;
    y[i] = double(Y[i]) / kSubpixelOne;
  }
  t.x0 = float(x[0]);
  t.y0 = float(y[0]);
  const double det = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);

  t.z = make_plane(x, y, v[0]->z, v[1]->z, v[2]->z, det);
  const bool perspective = !(v[0]->q == v[1]->q && v[1]->q == v[2]->q);
  const double q[3] = {v[0]->q, v[1]->q, v[2]->q};
  t.q = perspective ? make_plane(x, y, q[0], q[1], q[2], det) : constant_plane(1.0f);

  // Colour: flat shading and constant colours are exact constants; otherwise
  // a plane of colour (affine) or of colour * q (perspective-correct).
  auto channel = [](const Vertex& w, int k) { return vertex_color(k == 0 ? w.r : k == 1 ? w.g : k == 2 ? w.b : w.a); };
  bool constant_color = true;
  for (int k = 0; k < 4; ++k)
    constant_color = constant_color && channel(*v[0], k) == channel(*v[1], k) && channel(*v[1], k) == channel(*v[2], k);
  if (st.shade_model == ShadeModel::Flat || constant_color) {
    const Vertex& src = st.shade_model == ShadeModel::Flat ? provoking : *v[0];
    for (int k = 0; k < 4; ++k) t.color[k] = constant_plane(channel(src, k));
    t.color_perspective = false;
  } else {
    for (int k = 0; k < 4; ++k) {
      const double a0 = channel(*v[0], k), a1 = channel(*v[1], k), a2 = channel(*v[2], k);
      t.color[k] = perspective ? make_plane(x, y, a0 * q[0], a1 * q[1], a2 * q[2], det) : make_plane(x, y, a0, a1, a2, det);
    }
    t.color_perspective = perspective;
  }

  // Untextured triangles get zero texture planes: the pairing test compares
  // them, and stale ones left by an earlier batch made whether a quad was
  // paired (and so RasterStats) depend on the buffer's history.
  t.s = constant_plane(0.0f);
  t.t = constant_plane(0.0f);
  t.tex_perspective = false;
  t.filter = st.mag_filter;
  t.filter_per_fragment = false;
  if (st.texture_enable && tex != nullptr) {
    if (perspective) {
      t.s = make_plane(x, y, v[0]->s * q[0], v[1]->s * q[1], v[2]->s * q[2], det);
      t.t = make_plane(x, y, v[0]->t * q[0], v[1]->t * q[1], v[2]->t * q[2], det);
      t.tex_perspective = true;
    } else {
      t.s = make_plane(x, y, v[0]->s, v[1]->s, v[2]->s, det);
      t.t = make_plane(x, y, v[0]->t, v[1]->t, v[2]->t, det);
    }
    // Level of detail. An affine triangle has one rho for all its fragments:
    // the texel-space derivatives, magnification when rho <= 1. A
    // perspective one has a rho per fragment: when the filters differ, each
    // fragment chooses (fragment_filter()); otherwise the choice is moot.
    t.filter_per_fragment = perspective && st.min_filter != st.mag_filter;
    const double s0 = v[0]->s, t0 = v[0]->t, q0 = q[0];
    auto deriv = [&](double dsq, double dq, double a) { return perspective ? (dsq - a * dq) / q0 : dsq; };
    const double dsdx = deriv(t.s.dx, t.q.dx, s0) * tex->width(), dsdy = deriv(t.s.dy, t.q.dy, s0) * tex->width();
    const double dtdx = deriv(t.t.dx, t.q.dx, t0) * tex->height(), dtdy = deriv(t.t.dy, t.q.dy, t0) * tex->height();
    const double rho2 = std::max(dsdx * dsdx + dtdx * dtdx, dsdy * dsdy + dtdy * dtdy);
    t.filter = rho2 <= 1.0 ? st.mag_filter : st.min_filter;
  }
  t.state = state;
  t.paired = false;
  return true;
}

unsigned setup_triangles_body(const TriangleInput* tri, int n, int fb_width, int fb_height, TriangleSetup* const* out) {
  unsigned kept = 0;
  for (int k = 0; k < n; ++k) {
    const TriangleInput& t = tri[k];
    if (setup_triangle_body(t.corners.v, *t.corners.provoking, *t.st, t.tex, fb_width, fb_height, t.state, *out[k]))
      kept |= 1u << k;
  }
  return kept;
}

bool setup_line_body(const LineVertex& a, const LineVertex& b, const PipelineState& st, int fb_width, int fb_height,
                uint32_t state, LineSetup& l) {
  if (!finite_xy(a.x, a.y) || !finite_xy(b.x, b.y) || !std::isfinite(a.z) || !std::isfinite(b.z)) return false;
  l.x0 = a.x;
  l.y0 = a.y;
  l.x1 = b.x;
  l.y1 = b.y;
  l.z0 = a.z;
  l.z1 = b.z;
  const float ca[4] = {vertex_color(a.r), vertex_color(a.g), vertex_color(a.b), vertex_color(a.a)};
  const float cb[4] = {vertex_color(b.r), vertex_color(b.g), vertex_color(b.b), vertex_color(b.a)};
  const bool flat = st.shade_model == ShadeModel::Flat;  // provoking vertex of line i is 2i + 1
  for (int k = 0; k < 4; ++k) {
    l.c0[k] = flat ? cb[k] : ca[k];
    l.c1[k] = cb[k];
  }
  l.dx = b.x - a.x;
  l.dy = b.y - a.y;
  l.len2 = l.dx * l.dx + l.dy * l.dy;
  l.smooth = st.line_smooth;
  l.state = state;
  PixelRect box;
  if (l.smooth) {
    if (!make_smooth_line_geometry(a.x, a.y, b.x, b.y, st.line_width, l.geom)) return false;
    // Bounds of the rectangle's corners; pixels whose square meets it.
    const float hx = -l.geom.uy * l.geom.hw, hy = l.geom.ux * l.geom.hw;
    const float xs[4] = {a.x + hx, b.x + hx, b.x - hx, a.x - hx};
    const float ys[4] = {a.y + hy, b.y + hy, b.y - hy, a.y - hy};
    std::copy(xs, xs + 4, l.corner_x);
    std::copy(ys, ys + 4, l.corner_y);
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) & 3;
      l.edge_slope[i] = ys[j] != ys[i] ? (xs[j] - xs[i]) / (ys[j] - ys[i]) : 0.0f;
    }
    float x0 = xs[0], x1 = xs[0], y0 = ys[0], y1 = ys[0];
    for (int i = 1; i < 4; ++i) {
      x0 = std::min(x0, xs[i]);
      x1 = std::max(x1, xs[i]);
      y0 = std::min(y0, ys[i]);
      y1 = std::max(y1, ys[i]);
    }
    box = {int(std::floor(x0)) - 1, int(std::floor(y0)) - 1, int(std::floor(x1)) + 1, int(std::floor(y1)) + 1};
  } else {
    int w = int(std::nearbyint(st.line_width));
    if (w < 1) w = 1;
    l.width = w;
    l.x_major = std::fabs(l.dx) >= std::fabs(l.dy);
    // 1/2048-pixel units: snapped to 8 sub-pixel bits (times 8), then GL's
    // perturbation (epsilon, epsilon^2) as (+2, +1) units. A snapped endpoint
    // then never lies on a diamond's boundary (see line_raster.cpp).
    const int64_t off = int64_t(w - 1) * 1024;  // (w - 1) / 2 pixels
    l.ax = snap(a.x) * 8 + 2;
    l.ay = snap(a.y) * 8 + 1;
    l.bx = snap(b.x) * 8 + 2;
    l.by = snap(b.y) * 8 + 1;
    if (l.x_major) {
      l.ay -= off;
      l.by -= off;
    } else {
      l.ax -= off;
      l.bx -= off;
    }
    const float ext = 0.5f * float(w) + 2.0f;
    box = {int(std::floor(std::min(a.x, b.x) - ext)), int(std::floor(std::min(a.y, b.y) - ext)),
           int(std::floor(std::max(a.x, b.x) + ext)), int(std::floor(std::max(a.y, b.y) + ext))};
  }
  l.box = clip_rect(box, fb_width, fb_height);
  return !l.box.empty();
}

unsigned setup_lines_body(const LineInput* in, int n, int fb_width, int fb_height, LineSetup* const* out) {
  unsigned kept = 0;
  for (int k = 0; k < n; ++k)
    if (setup_line_body(in[k].ends[0], in[k].ends[1], *in[k].st, fb_width, fb_height, in[k].state, *out[k]))
      kept |= 1u << k;
  return kept;
}

bool setup_point_body(const LineVertex& v, const PipelineState& st, int fb_width, int fb_height, uint32_t state,
                 PointSetup& p) {
  if (!finite_xy(v.x, v.y) || !std::isfinite(v.z)) return false;
  int size = int(std::nearbyint(st.point_size));
  if (size < 1) size = 1;
  PixelRect box;
  if (size % 2 == 1) {
    // Centred on the pixel centre floor(x) + 1/2.
    const int cx = int(std::floor(v.x)), cy = int(std::floor(v.y));
    box = {cx - (size - 1) / 2, cy - (size - 1) / 2, cx + (size - 1) / 2, cy + (size - 1) / 2};
  } else {
    // Centred on the pixel corner floor(x + 1/2).
    const int cx = int(std::floor(v.x + 0.5f)), cy = int(std::floor(v.y + 0.5f));
    box = {cx - size / 2, cy - size / 2, cx + size / 2 - 1, cy + size / 2 - 1};
  }
  p.box = clip_rect(box, fb_width, fb_height);
  p.z = v.z;
  p.c[0] = vertex_color(v.r);
  p.c[1] = vertex_color(v.g);
  p.c[2] = vertex_color(v.b);
  p.c[3] = vertex_color(v.a);
  p.state = state;
  return !p.box.empty();
}

}  // namespace
}  // namespace refsplat::detail
