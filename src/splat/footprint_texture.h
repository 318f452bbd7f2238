// Footprint textures: a kernel's footprint tabulated on an N x N texture
// covering [-extent, extent]^2 grid units around the splat centre (the
// thesis uses 32 x 32 and, for vector work, an extent of 2.1 while the
// footprint ends at 1.56).
#pragma once

#include "raster/texture.h"
#include "splat/kernels.h"

namespace refsplat {

struct FootprintTextureParams {
  int resolution = 32;
  double extent = crawfis_max::t;  // half the texture's width, in grid units
  TexelType type = TexelType::U8;
};

// LUMINANCE_ALPHA with L = A = F(r) / F(0) at each texel centre (u8: rounded
// to nearest). With `opaque_luminance`, L = 1 (an opacity-only footprint,
// for compositing with over).
Texture footprint_texture(const Kernel& kernel, const FootprintTextureParams& spec, bool opaque_luminance = false);

}  // namespace refsplat
