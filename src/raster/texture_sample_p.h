// Texture sampling arithmetic shared by the reference and the fast paths
// (private header). Every path that filters a texel calls these functions so
// that all paths perform the same float operations in the same order.
#pragma once

#include <cmath>

#include "raster/texture.h"

#ifndef REFSPLAT_INLINE
// The per-fragment helpers must inline into the raster loops.
#define REFSPLAT_INLINE inline __attribute__((always_inline))
#endif

namespace refsplat::detail {

// A non-finite coordinate samples as 0 (GL leaves it undefined; this keeps
// every later integer conversion defined).
REFSPLAT_INLINE float finite_or_zero(float s) { return std::fabs(s) <= 3.0e38f ? s : 0.0f; }

// The coordinate after the wrap mode's clamp (GL 1.5 3.8.7); REPEAT keeps
// only the fractional part so that huge coordinates stay exact in int.
REFSPLAT_INLINE float wrap_coordinate(float s, TexWrap wrap, int n) {
  s = finite_or_zero(s);
  switch (wrap) {
    case TexWrap::Repeat:
      return s - std::floor(s);
    case TexWrap::Clamp:
      return s < 0.0f ? 0.0f : (s > 1.0f ? 1.0f : s);
    case TexWrap::ClampToEdge: {
      const float lo = 1.0f / float(2 * n);
      const float hi = 1.0f - lo;
      return s < lo ? lo : (s > hi ? hi : s);
    }
  }
  return s;
}

// Texel index after wrapping; -1 means "outside: read the border colour".
REFSPLAT_INLINE int wrap_index(int i, TexWrap wrap, int n) {
  switch (wrap) {
    case TexWrap::Repeat:
      if ((n & (n - 1)) == 0) return i & (n - 1);  // the same value, without a division
      return ((i % n) + n) % n;
    case TexWrap::Clamp:
      return (i < 0 || i >= n) ? -1 : i;
    case TexWrap::ClampToEdge:
      return i < 0 ? 0 : (i >= n ? n - 1 : i);
  }
  return i;
}

// NEAREST never reads the border: floor(u) is clamped into the image for
// CLAMP as well (u = n happens at s = 1).
REFSPLAT_INLINE int nearest_index(float u, TexWrap wrap, int n) {
  int i = int(std::floor(u));
  if (wrap == TexWrap::Repeat) return ((i % n) + n) % n;
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

// The border colour in the texture's base format (L = R, A = A).
REFSPLAT_INLINE float border_channel(const Rgba& border, TexFormat f, int c) {
  switch (f) {
    case TexFormat::Luminance:
      return border[0];
    case TexFormat::LuminanceAlpha:
      return c == 0 ? border[0] : border[3];
    case TexFormat::Rgba:
      return border[c];
  }
  return 0.0f;
}

REFSPLAT_INLINE float fetch(const Texture& tex, const Rgba& border, int i, int j, int c) {
  if (i < 0 || j < 0) return border_channel(border, tex.format(), c);
  return tex.texel(i, j, c);
}

// One LINEAR tap set: the four texel indices and the weights.
struct LinearTaps {
  int i0, i1, j0, j1;
  float w00, w10, w01, w11;
};

// The unwrapped index floor(u - 1/2), in [-1, n - 1] for every wrap mode
// (wrap_coordinate bounds u to [0, n]), and the weight alpha of index + 1.
REFSPLAT_INLINE void linear_axis_raw(float s, TexWrap wrap, int n, int& raw, float& alpha) {
  const float u = wrap_coordinate(s, wrap, n) * float(n);
  const float a = u - 0.5f;
  const float fl = std::floor(a);
  alpha = a - fl;
  raw = int(fl);
}

REFSPLAT_INLINE void linear_axis(float s, TexWrap wrap, int n, int& i0, int& i1, float& alpha) {
  int i;
  linear_axis_raw(s, wrap, n, i, alpha);
  i0 = wrap_index(i, wrap, n);
  i1 = wrap_index(i + 1, wrap, n);
}

REFSPLAT_INLINE LinearTaps linear_taps(const Texture& tex, const SamplerState& smp, float s, float t) {
  LinearTaps k;
  float a, b;
  linear_axis(s, smp.wrap_s, tex.width(), k.i0, k.i1, a);
  linear_axis(t, smp.wrap_t, tex.height(), k.j0, k.j1, b);
  const float na = 1.0f - a, nb = 1.0f - b;
  k.w00 = na * nb;
  k.w10 = a * nb;
  k.w01 = na * b;
  k.w11 = a * b;
  return k;
}

REFSPLAT_INLINE float linear_channel(const Texture& tex, const Rgba& border, const LinearTaps& k, int c) {
  return k.w00 * fetch(tex, border, k.i0, k.j0, c) + k.w10 * fetch(tex, border, k.i1, k.j0, c) +
         k.w01 * fetch(tex, border, k.i0, k.j1, c) + k.w11 * fetch(tex, border, k.i1, k.j1, c);
}

REFSPLAT_INLINE TexelValue sample(const Texture& tex, const SamplerState& smp, float s, float t) {
  TexelValue out{{0, 0, 0, 0}};
  const int nc = tex.channels();
  if (smp.filter == TexFilter::Nearest) {
    const float u = wrap_coordinate(s, smp.wrap_s, tex.width()) * float(tex.width());
    const float v = wrap_coordinate(t, smp.wrap_t, tex.height()) * float(tex.height());
    const int i = nearest_index(u, smp.wrap_s, tex.width());
    const int j = nearest_index(v, smp.wrap_t, tex.height());
    for (int c = 0; c < nc; ++c) out.v[c] = tex.texel(i, j, c);
    return out;
  }
  const LinearTaps k = linear_taps(tex, smp, s, t);
  for (int c = 0; c < nc; ++c) out.v[c] = linear_channel(tex, smp.border, k, c);
  return out;
}

}  // namespace refsplat::detail
