#include "raster/noop_fragments_p.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace refsplat::detail {

namespace {

uint32_t bits_of(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

bool in_unit(float v) { return bits_of(v) <= bits_of(1.0f); }  // +0 .. 1: no sign bit, no NaN

bool never_negative(BlendFactor f) {
  return f != BlendFactor::OneMinusDstColor && f != BlendFactor::OneMinusDstAlpha &&
         f != BlendFactor::SrcAlphaSaturate;
}

}  // namespace

bool zero_alpha_is_noop(const PipelineState& st, const Texture* tex) {
  if (!st.blend_enable) return false;
  if (st.blend_src != BlendFactor::SrcAlpha && st.blend_src != BlendFactor::Zero) return false;
  if (st.blend_dst != BlendFactor::OneMinusSrcAlpha) return false;
  if (st.depth_test && st.depth_write) return false;  // a passing fragment writes its depth
  if (st.texture_enable && tex != nullptr) {
    // The fragment's alpha after the texture environment (GL 1.5 tables
    // 3.22, 3.23): the colour's alpha times the texel's, or the colour's
    // own, except REPLACE of a format with alpha, which takes the texel's.
    const bool texel_alpha = tex->format() != TexFormat::Luminance;
    if (st.env_mode == TexEnvMode::Replace && texel_alpha) return false;
  }
  return true;
}

bool sign_safe_state(const PipelineState& st, const Texture* tex) {
  if (st.texture_enable && tex != nullptr) {
    if (tex->has_negative_zero()) return false;
    if (st.env_mode == TexEnvMode::Blend)
      for (int k = 0; k < 4; ++k)
        if (!in_unit(st.env_color[k])) return false;
  }
  return !st.blend_enable || (never_negative(st.blend_src) && never_negative(st.blend_dst));
}

bool all_states_sign_safe(const DrawList& dl) {
  for (const PipelineState& st : dl.states()) {
    const Texture* tex = st.texture_enable && st.texture < dl.textures().size() ? &dl.texture(st.texture) : nullptr;
    if (!sign_safe_state(st, tex)) return false;
  }
  return true;
}

bool planes_sign_clean(const Framebuffer& fb) {
  // No -0 and no NaN: every value's bits at most +inf's.
  uint32_t worst = 0;
  for (int k = 0; k < 4; ++k) {
    const float* p = fb.plane_f32(k);
    for (size_t i = 0; i < fb.pixel_count(); ++i) worst = std::max(worst, bits_of(p[i]));
  }
  return worst <= bits_of(HUGE_VALF);
}

}  // namespace refsplat::detail
