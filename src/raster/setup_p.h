// Primitive setup results (private header): what binning and the per-tile
// raster loops need, computed once per primitive.
#pragma once

#include <algorithm>

#include <cstdint>
#include <cstring>

#include "raster/drawlist.h"
#include "raster/line_coverage.h"

namespace refsplat::detail {

// Sub-pixel precision of triangle vertices (GL's "8 sub-pixel bits").
constexpr int kSubpixelBits = 8;
constexpr int kSubpixelOne = 1 << kSubpixelBits;
// Vertices must lie inside +-kMaxCoord pixels; primitives outside are dropped
// (counted as rejected) so that every fixed-point product fits in int64.
constexpr float kMaxCoord = 32768.0f;

// An attribute as a plane in window space, evaluated at offsets X, Y of the
// pixel centre from the triangle's reference vertex. The evaluation order is
// part of the determinism contract: ((c + dx * X) + dy * Y).
struct Plane {
  float c = 0, dx = 0, dy = 0;
  float at(float X, float Y) const { return (c + dx * X) + dy * Y; }
};

struct PixelRect {
  int x0, y0, x1, y1;  // inclusive
  bool empty() const { return x0 > x1 || y0 > y1; }
};

struct TriangleSetup {
  PixelRect box;              // pixel bounds, clipped to the framebuffer
  int64_t ea[3], eb[3], ec[3];  // edge i: E = ea*px + eb*py + ec; inside iff every E >= 0
  float x0, y0;               // the reference vertex (vertex 0, snapped)
  Plane z, q;
  Plane color[4];
  Plane s, t;
  bool color_perspective;  // colour planes hold colour * q
  bool tex_perspective;    // s, t planes hold s * q, t * q
  TexFilter filter;        // the min or mag filter, when the same for every fragment
  // A perspective triangle with min != mag filters: the scale factor rho
  // varies over it, so each fragment chooses (GL 1.5 3.8.8; fragment_filter()).
  bool filter_per_fragment;
  uint32_t state;
  // A quad whose two triangles have bit-identical attribute planes (every
  // screen-aligned splat square) is drawn as one primitive by the fast paths:
  // the second triangle's edges are kept here, and pixels are those of
  // either triangle. This changes no pixel value (the planes are the same
  // bits) and saves the partial spans along the diagonal.
  bool paired = false;
  int64_t ea2[3], eb2[3], ec2[3];
};

// Row span of one edge triple: the pixels px in [lo, hi] of row py whose
// centres pass all three edge tests. Exact integer arithmetic, so every path
// walks the same pixels.
inline bool edge_row_span(const int64_t* ea, const int64_t* eb, const int64_t* ec, int py, int xmin, int xmax, int& lo,
                          int& hi) {
  int64_t l = xmin, h = xmax;
  for (int i = 0; i < 3; ++i) {
    const int64_t e = eb[i] * py + ec[i];  // E at px = 0
    const int64_t a = ea[i];
    if (a == 0) {
      if (e < 0) return false;
    } else if (a > 0) {
      // a*px + e >= 0  <=>  px >= ceil(-e / a)
      const int64_t n = -e;
      const int64_t q = n >= 0 ? (n + a - 1) / a : -((-n) / a);
      if (q > l) l = q;
    } else {
      // a*px + e >= 0  <=>  px <= floor(e / -a)
      const int64_t d = -a;
      const int64_t q = e >= 0 ? e / d : -((-e + d - 1) / d);
      if (q < h) h = q;
    }
  }
  if (l > h) return false;
  lo = int(l);
  hi = int(h);
  return true;
}

// The spans of row py of a triangle (or of both triangles of a paired quad,
// joined when they touch). Returns how many of lo/hi[0..1] are filled.
inline int triangle_row_spans(const TriangleSetup& t, int py, int xmin, int xmax, int lo[2], int hi[2]) {
  int n = edge_row_span(t.ea, t.eb, t.ec, py, xmin, xmax, lo[0], hi[0]) ? 1 : 0;
  if (!t.paired) return n;
  int l2, h2;
  if (!edge_row_span(t.ea2, t.eb2, t.ec2, py, xmin, xmax, l2, h2)) return n;
  if (n == 0) {
    lo[0] = l2, hi[0] = h2;
    return 1;
  }
  if (l2 == hi[0] + 1) {
    hi[0] = h2;
    return 1;
  }
  if (h2 + 1 == lo[0]) {
    lo[0] = l2;
    return 1;
  }
  lo[1] = l2, hi[1] = h2;
  return 2;
}

// A row span of the two triangles of a quad drawn together (raster_simd_quad()'s
// quads, whose planes differ): pixels lo..cut-1 belong to the left
// triangle, cut..hi to the other; left_a says whether the left one is a.
struct QuadRowSpan {
  int lo, hi, cut;
  bool left_a;
};

// The spans of row py of quad (a, b): one when the two triangles' spans
// touch, else each triangle's own, a's first (so a pixel that both cover,
// in a quad that folds over itself, sees a's fragment before b's, as when
// the triangles are drawn one after the other). Returns how many are filled.
inline int quad_row_spans(const TriangleSetup& a, const TriangleSetup& b, int py, int xmin, int xmax,
                          QuadRowSpan s[2]) {
  int la = 0, ha = -1, lb = 0, hb = -1;
  const bool in_a = edge_row_span(a.ea, a.eb, a.ec, py, xmin, xmax, la, ha);
  const bool in_b = edge_row_span(b.ea, b.eb, b.ec, py, xmin, xmax, lb, hb);
  if (in_a && in_b && lb == ha + 1) {
    s[0] = {la, hb, lb, true};
    return 1;
  }
  if (in_a && in_b && hb + 1 == la) {
    s[0] = {lb, ha, la, false};
    return 1;
  }
  int n = 0;
  if (in_a) s[n++] = {la, ha, ha + 1, true};
  if (in_b) s[n++] = {lb, hb, hb + 1, false};
  return n;
}

// True when two triangles' attributes are the same bits, so that one set of
// planes serves both (see TriangleSetup::paired).
inline bool same_attributes(const TriangleSetup& a, const TriangleSetup& b) {
  auto same = [](const Plane& p, const Plane& q) {
    return std::memcmp(&p, &q, sizeof(Plane)) == 0;
  };
  if (std::memcmp(&a.x0, &b.x0, sizeof(float)) != 0 || std::memcmp(&a.y0, &b.y0, sizeof(float)) != 0) return false;
  if (!same(a.z, b.z) || !same(a.q, b.q) || !same(a.s, b.s) || !same(a.t, b.t)) return false;
  for (int k = 0; k < 4; ++k)
    if (!same(a.color[k], b.color[k])) return false;
  return a.color_perspective == b.color_perspective && a.tex_perspective == b.tex_perspective &&
         a.filter == b.filter && a.filter_per_fragment == b.filter_per_fragment && a.state == b.state;
}

struct LineSetup {
  PixelRect box;
  float x0, y0, x1, y1;  // window coordinates as given
  float z0, z1;
  float c0[4], c1[4];
  float dx, dy, len2;    // for the colour parameter t
  bool smooth;
  bool x_major;   // aliased
  int width;      // aliased: rounded width
  uint32_t state;
  // Aliased lines, in 1/2048 pixel units with GL's endpoint perturbation
  // built in (see aliased_line_p.h). Before the smooth lines' fields, so
  // that an aliased line's raster reads the set-up's first 128 bytes only.
  int64_t ax, ay, bx, by;
  SmoothLineGeometry geom;  // smooth lines
  float corner_x[4], corner_y[4];  // the rectangle's corners, in order around it
  float edge_slope[4];             // dx/dy of edge i (corner i to i + 1); 0 when horizontal
};

struct PointSetup {
  PixelRect box;  // the fragments of the point (before clipping to a tile)
  float z;
  float c[4];
  uint32_t state;
};

enum class PrimKind : uint8_t { Triangle, Line, Point };

// The filter of one fragment of a triangle with filter_per_fragment (GL 1.5
// 3.8.8): rho^2 = max((du/dx)^2 + (dv/dx)^2, (du/dy)^2 + (dv/dy)^2), the
// exact scale factor (GL allows approximations; this is none), from the
// derivatives of s = S / Q at the fragment, u = s * width, v = t * height.
// (X, Y) are relative to the setup's vertex 0, s and t the fragment's
// coordinates, w = 1 / Q as the raster computed them. Magnification when
// rho <= 1 (no mipmaps: c = 0).
inline TexFilter fragment_filter(const TriangleSetup& t, TexFilter min_filter, TexFilter mag_filter, int width, int height,
                                 float s, float tt, float w) {
  const double qdx = t.q.dx, qdy = t.q.dy;
  const double dsdx = (double(t.s.dx) - double(s) * qdx) * double(w) * width;
  const double dsdy = (double(t.s.dy) - double(s) * qdy) * double(w) * width;
  const double dtdx = (double(t.t.dx) - double(tt) * qdx) * double(w) * height;
  const double dtdy = (double(t.t.dy) - double(tt) * qdy) * double(w) * height;
  const double rho2 = std::max(dsdx * dsdx + dtdx * dtdx, dsdy * dsdy + dtdy * dtdy);
  return rho2 <= 1.0 ? mag_filter : min_filter;
}

}  // namespace refsplat::detail
