// A built-in DrawList that exercises the raster core with no input data:
// an opaque floor, translucent textured splats (BLEND env) tested against it
// without depth writes, a spiral of smooth lines, aliased lines and points.
#pragma once

#include "raster/drawlist.h"

namespace refsplat {

DrawList make_demo_drawlist(int width, int height);

// A smooth radial bump as an n x n LUMINANCE_ALPHA 8-bit texture: intensity
// sqrt((1 - r^2)^2), opacity (1 - r^2)^2 inside the unit disc. A stand-in
// splat footprint for the demo and the raster benchmarks.
Texture radial_bump_texture(int n);

}  // namespace refsplat
