// The fast-path key (private header). Every pipeline state falls in one
// state class: texture format and env mode, blend setup, depth mode,
// framebuffer format, smooth or aliased lines. The class is computed once
// per state (never per pixel) and indexes one table per primitive kind and
// tier, built at compile time by the file that holds the kernels:
//
//   tier     triangles (and quads)                       lines
//   scalar   kScalarTriangleKernels (fast_triangle)      kScalarLineKernels (line_raster)
//   simd     kSimd{Triangle,Quad}Kernels (fast_triangle_avx2)   kSimdLineKernels (line_raster, smooth_line_avx2)
//   wide     kWide{Triangle,Quad}Kernels (fast_triangle_avx512) kWideLineKernels (smooth_line_avx512),
//                                                               kWideAliasedLineKernels (aliased_line_avx512)
//
// select_kernels() looks a state up in the tables of the requested tier
// (RasterOptions::path) and falls back tier by tier: wide -> simd -> scalar
// -> reference. Every kernel computes exactly the reference path's bits
// (tests/raster_paths_test.cpp runs all tiers against each other).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "raster/fragment_classes_p.h"
#include "raster/renderer.h"
#include "raster/tile_raster_p.h"

namespace refsplat::detail {

// Texture format and env mode of the textured classes (None: untextured).
enum class TexKind : uint8_t { None, LA_Blend, LA_Modulate, L_Modulate, RGBA_Modulate, Count };

constexpr TexFormat format_of(TexKind k) {
  return k == TexKind::L_Modulate      ? TexFormat::Luminance
         : k == TexKind::RGBA_Modulate ? TexFormat::Rgba
                                       : TexFormat::LuminanceAlpha;
}
constexpr TexEnvMode env_of(TexKind k) { return k == TexKind::LA_Blend ? TexEnvMode::Blend : TexEnvMode::Modulate; }

struct StateKey {
  TexKind tex = TexKind::None;
  BlendKind blend = BlendKind::None;
  DepthKind depth = DepthKind::Off;
  bool unorm8 = false;  // the framebuffer's format
  bool smooth = false;  // lines: anti-aliased
};

// The texture part of the key; false for texture formats and env modes no
// fast triangle kernel covers. Lines are not textured (GL 1.5 3.4 draws
// them with the fragment's colour here), so only triangles ask.
bool classify_texture(const PipelineState& st, const Texture* tex, TexKind& kind);

constexpr size_t kTexKinds = size_t(TexKind::Count), kBlendKinds = size_t(BlendKind::Count),
                 kDepthKinds = size_t(DepthKind::Count);
constexpr size_t kTriangleKeys = kTexKinds * kBlendKinds * kDepthKinds * 2;
constexpr size_t kLineKeys = kBlendKinds * kDepthKinds * 2 * 2;

// Table indices, and their inverses for the tables' builders.
constexpr size_t triangle_index(TexKind t, BlendKind b, DepthKind d, bool u8) {
  return ((size_t(t) * kBlendKinds + size_t(b)) * kDepthKinds + size_t(d)) * 2 + size_t(u8);
}
constexpr size_t line_index(BlendKind b, DepthKind d, bool u8, bool smooth) {
  return ((size_t(b) * kDepthKinds + size_t(d)) * 2 + size_t(u8)) * 2 + size_t(smooth);
}
constexpr TexKind triangle_key_tex(size_t i) { return TexKind(i / (2 * kDepthKinds * kBlendKinds)); }
constexpr BlendKind triangle_key_blend(size_t i) { return BlendKind(i / (2 * kDepthKinds) % kBlendKinds); }
constexpr DepthKind triangle_key_depth(size_t i) { return DepthKind(i / 2 % kDepthKinds); }
constexpr bool triangle_key_u8(size_t i) { return i % 2 != 0; }
constexpr BlendKind line_key_blend(size_t i) { return BlendKind(i / (4 * kDepthKinds)); }
constexpr DepthKind line_key_depth(size_t i) { return DepthKind(i / 4 % kDepthKinds); }
constexpr bool line_key_u8(size_t i) { return i / 2 % 2 != 0; }
constexpr bool line_key_smooth(size_t i) { return i % 2 != 0; }
static_assert(triangle_index(TexKind(kTexKinds - 1), BlendKind(kBlendKinds - 1), DepthKind(kDepthKinds - 1), true) + 1 ==
              kTriangleKeys);
static_assert(line_index(BlendKind(kBlendKinds - 1), DepthKind(kDepthKinds - 1), true, true) + 1 == kLineKeys);
static_assert(triangle_key_tex(kTriangleKeys - 1) == TexKind(kTexKinds - 1) && triangle_key_u8(1) && !triangle_key_u8(2));
static_assert(line_key_blend(kLineKeys - 1) == BlendKind(kBlendKinds - 1) && line_key_smooth(1) && line_key_u8(2));

using TriangleKernels = std::array<TriangleRasterFn, kTriangleKeys>;
using QuadKernels = std::array<QuadRasterFn, kTriangleKeys>;
using LineKernels = std::array<LineRasterFn, kLineKeys>;
using LineBatchKernels = std::array<LineBatchFn, kLineKeys>;
// A null entry: the tier has no kernel for the class. The SIMD triangle
// kernels of textured classes read the texture's tap table and need one.
extern const TriangleKernels kScalarTriangleKernels;
extern const TriangleKernels kSimdTriangleKernels;
extern const TriangleKernels kWideTriangleKernels;
// The simd and wide tiers also draw both triangles of a quad in one pass
// (a splat's rows then fill one group instead of two half-empty ones).
extern const QuadKernels kSimdQuadKernels;
extern const QuadKernels kWideQuadKernels;
extern const LineKernels kScalarLineKernels;
extern const LineKernels kSimdLineKernels;
extern const LineKernels kWideLineKernels;         // smooth lines
extern const LineBatchKernels kWideLineBatchKernels;  // smooth lines, several at once
extern const LineKernels kWideAliasedLineKernels;  // aliased lines

// True when this CPU runs the simd tier's kernels (AVX2).
bool cpu_has_simd();
// True when this CPU runs the wide tier's kernels (AVX-512 F, BW, DQ, VL).
bool cpu_has_wide();

struct StateKernels {
  TriangleRasterFn triangle = nullptr;  // null: the reference path
  QuadRasterFn quad = nullptr;          // the triangle kernel's tier's; null: a quad is two triangles
  LineRasterFn line = nullptr;          // null: the reference path
  LineBatchFn lines = nullptr;          // the line kernel's tier's, for a run of lines; null: one by one
  const TapTable* taps = nullptr;       // the bound texture's tap table, when built
};
StateKernels select_kernels(const PipelineState& st, const Texture* tex, ColorFormat fb_format, RasterPath path);

}  // namespace refsplat::detail
