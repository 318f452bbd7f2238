#include "raster/fast_paths_p.h"

#include "raster/texture_taps_p.h"

namespace refsplat::detail {

bool classify_texture(const PipelineState& st, const Texture* tex, TexKind& kind) {
  kind = TexKind::None;
  if (!st.texture_enable || tex == nullptr) return true;
  const TexFormat f = tex->format();
  if (f == TexFormat::LuminanceAlpha && st.env_mode == TexEnvMode::Blend)
    kind = TexKind::LA_Blend;
  else if (f == TexFormat::LuminanceAlpha && st.env_mode == TexEnvMode::Modulate)
    kind = TexKind::LA_Modulate;
  else if (f == TexFormat::Luminance && st.env_mode == TexEnvMode::Modulate)
    kind = TexKind::L_Modulate;
  else if (f == TexFormat::Rgba && st.env_mode == TexEnvMode::Modulate)
    kind = TexKind::RGBA_Modulate;
  else
    return false;
  return true;
}

bool cpu_has_simd() {
#if defined(__x86_64__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
#else
  return false;  // no SIMD tier on other machines: the SIMD path is the scalar tier there
#endif
}

bool cpu_has_wide() {
#if defined(__x86_64__)
  static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  return avx512;
#else
  return false;
#endif
}

StateKernels select_kernels(const PipelineState& st, const Texture* tex, ColorFormat fb_format, RasterPath path) {
  StateKernels k;
  StateKey key;
  if (path == RasterPath::Reference || !classify_fragment_state(st, key.blend, key.depth)) return k;
  key.unorm8 = fb_format == ColorFormat::Unorm8;
  key.smooth = st.line_smooth;
  const bool wide = path == RasterPath::Wide && cpu_has_wide();
  const bool simd = (path == RasterPath::Simd || path == RasterPath::Wide) && cpu_has_simd();
  const size_t li = line_index(key.blend, key.depth, key.unorm8, key.smooth);
  if (wide) k.line = key.smooth ? kWideLineKernels[li] : kWideAliasedLineKernels[li];
  if (wide && key.smooth) k.lines = kWideLineBatchKernels[li];
  if (k.line == nullptr && simd) k.line = kSimdLineKernels[li];
  if (k.line == nullptr) k.line = kScalarLineKernels[li];
  if (!classify_texture(st, tex, key.tex)) return k;
  if (key.tex != TexKind::None) k.taps = tap_table_for(*tex, st.wrap_s, st.wrap_t, st.border_color);
  const size_t ti = triangle_index(key.tex, key.blend, key.depth, key.unorm8);
  const bool have_taps = key.tex == TexKind::None || k.taps != nullptr;
  if (wide && have_taps) k.triangle = kWideTriangleKernels[ti], k.quad = kWideQuadKernels[ti];
  if (k.triangle == nullptr && simd && have_taps) k.triangle = kSimdTriangleKernels[ti], k.quad = kSimdQuadKernels[ti];
  if (k.triangle == nullptr) k.triangle = kScalarTriangleKernels[ti];
  return k;
}

}  // namespace refsplat::detail
