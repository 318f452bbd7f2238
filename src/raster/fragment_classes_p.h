// The per-fragment state classes the fast paths specialise on (private
// header): five blend setups and three depth modes, with alpha testing off.
// write_fragment<B, D> is fragment_ops() with the state folded into
// constants: the same float operations in the same order.
#pragma once

#include "raster/fragment_p.h"

namespace refsplat::detail {

// Absorb is (ZERO, ONE_MINUS_SRC_ALPHA): absorption-only splats, and the
// `keep` pass of a brick's layer (src/cluster/bricks.h).
enum class BlendKind { None, Over, PremultipliedOver, Add, Absorb, Count };
enum class DepthKind { Off, LessNoWrite, LessWrite, Count };

// False for states outside the classes (alpha test, other factors or funcs).
inline bool classify_fragment_state(const PipelineState& st, BlendKind& bk, DepthKind& dk) {
  if (st.alpha_test) return false;
  if (!st.blend_enable)
    bk = BlendKind::None;
  else if (st.blend_src == BlendFactor::SrcAlpha && st.blend_dst == BlendFactor::OneMinusSrcAlpha)
    bk = BlendKind::Over;
  else if (st.blend_src == BlendFactor::One && st.blend_dst == BlendFactor::OneMinusSrcAlpha)
    bk = BlendKind::PremultipliedOver;
  else if (st.blend_src == BlendFactor::One && st.blend_dst == BlendFactor::One)
    bk = BlendKind::Add;
  else if (st.blend_src == BlendFactor::Zero && st.blend_dst == BlendFactor::OneMinusSrcAlpha)
    bk = BlendKind::Absorb;
  else
    return false;
  if (!st.depth_test)
    dk = DepthKind::Off;
  else if (st.depth_func == CompareFunc::Less)
    dk = st.depth_write ? DepthKind::LessWrite : DepthKind::LessNoWrite;
  else
    return false;
  return true;
}

// The depth part of fragment_ops(); false when the fragment is discarded.
template <DepthKind DK>
REFSPLAT_INLINE bool depth_pass(Framebuffer& fb, size_t pixel, float z) {
  if constexpr (DK == DepthKind::Off) {
    return true;
  } else {
    float& d = fb.depth_data()[pixel];
    if (!(z < d)) return false;
    if constexpr (DK == DepthKind::LessWrite) d = z;
    return true;
  }
}

// The blend-and-store part of fragment_ops().
template <BlendKind BK>
REFSPLAT_INLINE void blend_store(Framebuffer& fb, size_t pixel, const float c[4]) {
  if constexpr (BK == BlendKind::None) {
    store_color(fb, pixel, c);
  } else {
    float dst[4];
    load_dst(fb, pixel, dst);
    float out[4];
    for (int k = 0; k < 4; ++k) {
      if constexpr (BK == BlendKind::Over) out[k] = blend_channel(c[k], c[3], dst[k], 1.0f - c[3]);
      if constexpr (BK == BlendKind::PremultipliedOver) out[k] = blend_channel(c[k], 1.0f, dst[k], 1.0f - c[3]);
      if constexpr (BK == BlendKind::Add) out[k] = blend_channel(c[k], 1.0f, dst[k], 1.0f);
      if constexpr (BK == BlendKind::Absorb) out[k] = blend_channel(c[k], 0.0f, dst[k], 1.0f - c[3]);
    }
    store_color(fb, pixel, out);
  }
}

template <BlendKind BK, DepthKind DK>
REFSPLAT_INLINE void write_fragment(Framebuffer& fb, int x, int y, const float c[4], float z) {
  const size_t pixel = size_t(y) * size_t(fb.width()) + size_t(x);
  if (depth_pass<DK>(fb, pixel, z)) blend_store<BK>(fb, pixel, c);
}

}  // namespace refsplat::detail
