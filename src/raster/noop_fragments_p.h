// Triangles whose fragments cannot change the framebuffer (private header).
//
// A transfer function that maps part of the data range to opacity 0 gives
// splats whose colour's alpha is exactly 0: in the tornado texture-splat
// frame, 16 % of them. Under the splatting blends such a fragment leaves its
// pixel as it was, bit for bit:
//
//   fragment alpha    a = 0 * At = +-0 (modulate and blend envs, any finite
//                     texel), or the colour's own 0 (untextured, decal)
//   SRC_ALPHA:        source term s * (+-0) = +-0 (every s here is finite)
//   ONE_MINUS_SRC_ALPHA:  destination term d * (1 - (+-0)) = d * 1 = d
//   and (+-0) + d = d for every d except -0 and a signalling NaN.
//
// A passing depth test writes nothing without a depth write, and an alpha
// test can only drop the fragment. The tiers other than the reference
// therefore drop such a triangle at set-up; the reference draws it, and the
// tier tests compare the two. A float framebuffer holding -0 or a NaN, or a
// DrawList that could write a -0 (a -0 texel, an env colour outside [0, 1],
// a blend factor that turns negative), turns the drop off for the whole
// rasterize() call. An 8-bit framebuffer is exact
// either way: a pixel reads back as c / 255, and c / 255 * 1 + 0 rounds to c.
#pragma once

#include "raster/drawlist.h"
#include "raster/framebuffer.h"
#include "raster/setup_p.h"

namespace refsplat::detail {

// True when every fragment of a triangle of state st whose alpha plane is
// zero leaves its pixel unchanged (given all_states_sign_safe() and a
// framebuffer that holds no -0 or NaN).
bool zero_alpha_is_noop(const PipelineState& st, const Texture* tex);

// True when the triangle's alpha plane is zero everywhere (flat or
// constant alpha 0, or all three vertices' alpha 0), so that every
// fragment's alpha is +0 before texturing.
inline bool zero_alpha(const TriangleSetup& t) {
  const Plane& a = t.color[3];
  return a.c == 0.0f && a.dx == 0.0f && a.dy == 0.0f;
}

// A state that, drawn into a framebuffer whose values are all +0 or more,
// writes only values that are +0 or more (so never -0): its texture has no
// -0 texel, its env colour lies in [0, 1], and no blend factor can turn
// negative (1 - dst and the saturate can, once dst exceeds 1).
bool sign_safe_state(const PipelineState& st, const Texture* tex);

// Every state of dl is sign-safe.
bool all_states_sign_safe(const DrawList& dl);

// No value in fb's float colour planes is -0 or NaN (a scan of the planes;
// Framebuffer::known_sign_clean() spares it when the framebuffer knows).
bool planes_sign_clean(const Framebuffer& fb);

}  // namespace refsplat::detail
