// The raster benchmark workloads of the foundation issue, defined exactly so
// they compare with Mesa llvmpipe measured on the same machine kind.
#pragma once

#include "raster/drawlist.h"

namespace refsplat::bench {

// T: 262,144 screen-aligned 32x32-pixel quads scattered over a 512x512
// image, a 32x32 LUMINANCE_ALPHA 8-bit texture (a smooth radial bump), env
// BLEND with an env colour, per-quad colour, blend SRC_ALPHA /
// ONE_MINUS_SRC_ALPHA, depth test LESS with depth write off.
DrawList textured_quads_workload(int quads = 262144);

// L: 2,000,000 lines 10-15 px long, random directions, per-vertex colours,
// the same blend and depth state; smooth (anti-aliased) or aliased.
DrawList lines_workload(bool smooth, int lines = 2000000);

}  // namespace refsplat::bench
