// Per-fragment operations shared by every raster path (private header):
// texture environment, alpha test, depth test, blending and the colour write.
//
// The reference path calls these with the state read at run time; the fast
// paths call the same functions with compile-time constants. Because both run
// literally the same float operations in the same order, they agree bit for
// bit (checked by tests/raster_paths_test.cpp).
#pragma once

#include "raster/framebuffer.h"
#include "raster/state.h"
#include "raster/texture.h"

#ifndef REFSPLAT_INLINE
// The per-fragment helpers must inline into the raster loops.
#define REFSPLAT_INLINE inline __attribute__((always_inline))
#endif

namespace refsplat::detail {

REFSPLAT_INLINE float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

REFSPLAT_INLINE bool compare(CompareFunc f, float a, float b) {
  switch (f) {
    case CompareFunc::Never:
      return false;
    case CompareFunc::Less:
      return a < b;
    case CompareFunc::Equal:
      return a == b;
    case CompareFunc::LessEqual:
      return a <= b;
    case CompareFunc::Greater:
      return a > b;
    case CompareFunc::NotEqual:
      return a != b;
    case CompareFunc::GreaterEqual:
      return a >= b;
    case CompareFunc::Always:
      return true;
  }
  return false;
}

// GL 1.5 tables 3.22 / 3.23 for the base formats L, LA and RGBA.
// c holds the fragment colour Cf/Af on entry and Cv/Av on return.
REFSPLAT_INLINE void texture_env(TexEnvMode mode, TexFormat fmt, const Rgba& cc, const TexelValue& t, float c[4]) {
  switch (fmt) {
    case TexFormat::Luminance: {
      const float lt = t.v[0];
      switch (mode) {
        case TexEnvMode::Replace:
          c[0] = c[1] = c[2] = lt;
          break;
        case TexEnvMode::Modulate:
          for (int k = 0; k < 3; ++k) c[k] = c[k] * lt;
          break;
        case TexEnvMode::Blend:
          for (int k = 0; k < 3; ++k) c[k] = c[k] * (1.0f - lt) + cc[k] * lt;
          break;
        case TexEnvMode::Decal:  // undefined in GL for L; refsplat passes Cf through
          break;
      }
      return;
    }
    case TexFormat::LuminanceAlpha: {
      const float lt = t.v[0], at = t.v[1];
      switch (mode) {
        case TexEnvMode::Replace:
          c[0] = c[1] = c[2] = lt;
          c[3] = at;
          break;
        case TexEnvMode::Modulate:
          for (int k = 0; k < 3; ++k) c[k] = c[k] * lt;
          c[3] = c[3] * at;
          break;
        case TexEnvMode::Blend:
          for (int k = 0; k < 3; ++k) c[k] = c[k] * (1.0f - lt) + cc[k] * lt;
          c[3] = c[3] * at;
          break;
        case TexEnvMode::Decal:  // undefined in GL for LA; refsplat passes Cf through
          break;
      }
      return;
    }
    case TexFormat::Rgba: {
      switch (mode) {
        case TexEnvMode::Replace:
          for (int k = 0; k < 4; ++k) c[k] = t.v[k];
          break;
        case TexEnvMode::Modulate:
          for (int k = 0; k < 4; ++k) c[k] = c[k] * t.v[k];
          break;
        case TexEnvMode::Blend:
          for (int k = 0; k < 3; ++k) c[k] = c[k] * (1.0f - t.v[k]) + cc[k] * t.v[k];
          c[3] = c[3] * t.v[3];
          break;
        case TexEnvMode::Decal:
          for (int k = 0; k < 3; ++k) c[k] = c[k] * (1.0f - t.v[3]) + t.v[k] * t.v[3];
          break;
      }
      return;
    }
  }
}

// The factor for colour channel k (0..3) of src (fragment) and dst (buffer).
REFSPLAT_INLINE float blend_factor(BlendFactor f, int k, const float src[4], const float dst[4]) {
  switch (f) {
    case BlendFactor::Zero:
      return 0.0f;
    case BlendFactor::One:
      return 1.0f;
    case BlendFactor::SrcColor:
      return src[k];
    case BlendFactor::OneMinusSrcColor:
      return 1.0f - src[k];
    case BlendFactor::DstColor:
      return dst[k];
    case BlendFactor::OneMinusDstColor:
      return 1.0f - dst[k];
    case BlendFactor::SrcAlpha:
      return src[3];
    case BlendFactor::OneMinusSrcAlpha:
      return 1.0f - src[3];
    case BlendFactor::DstAlpha:
      return dst[3];
    case BlendFactor::OneMinusDstAlpha:
      return 1.0f - dst[3];
    case BlendFactor::SrcAlphaSaturate: {
      if (k == 3) return 1.0f;
      const float m = 1.0f - dst[3];
      return src[3] < m ? src[3] : m;
    }
  }
  return 0.0f;
}

// One channel of the blend equation; every path computes it this way.
REFSPLAT_INLINE float blend_channel(float s, float sf, float d, float df) { return s * sf + d * df; }

// Loads the destination colour as float.
REFSPLAT_INLINE void load_dst(const Framebuffer& fb, size_t pixel, float dst[4]) {
  if (fb.format() == ColorFormat::Float32) {
    for (int k = 0; k < 4; ++k) dst[k] = fb.plane_f32(k)[pixel];
  } else {
    for (int k = 0; k < 4; ++k) dst[k] = kUnorm8ToFloat[fb.plane_u8(k)[pixel]];
  }
}

REFSPLAT_INLINE void store_color(Framebuffer& fb, size_t pixel, const float c[4]) {
  if (fb.format() == ColorFormat::Float32) {
    for (int k = 0; k < 4; ++k) fb.plane_f32(k)[pixel] = c[k];
  } else {
    for (int k = 0; k < 4; ++k) fb.plane_u8(k)[pixel] = float_to_unorm8(c[k]);
  }
}

// Alpha test, depth test (+ write), blend and write for a textured-and-
// covered fragment colour c at depth z. Returns whether it was written.
REFSPLAT_INLINE bool fragment_ops(const PipelineState& st, Framebuffer& fb, int x, int y, float c[4], float z) {
  if (st.alpha_test && !compare(st.alpha_func, c[3], clamp01(st.alpha_ref))) return false;
  const size_t pixel = size_t(y) * fb.width() + x;
  if (st.depth_test) {
    float& d = fb.depth_data()[pixel];
    if (!compare(st.depth_func, z, d)) return false;
    if (st.depth_write) d = z;
  }
  if (st.blend_enable) {
    float dst[4];
    load_dst(fb, pixel, dst);
    float out[4];
    for (int k = 0; k < 4; ++k)
      out[k] = blend_channel(c[k], blend_factor(st.blend_src, k, c, dst), dst[k], blend_factor(st.blend_dst, k, c, dst));
    store_color(fb, pixel, out);
  } else {
    store_color(fb, pixel, c);
  }
  return true;
}

}  // namespace refsplat::detail
