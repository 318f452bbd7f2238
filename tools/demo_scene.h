// A built-in DrawList that exercises the raster core with no input data:
// an opaque floor, translucent textured splats (BLEND env) tested against it
// without depth writes, a spiral of smooth lines, aliased lines and points.
#pragma once

#include "raster/drawlist.h"

namespace refsplat {

DrawList make_demo_drawlist(int width, int height);

}  // namespace refsplat
