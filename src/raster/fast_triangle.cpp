// Specialised triangle raster routines (filled in below).
#include "raster/tile_raster_p.h"

namespace refsplat::detail {

TriangleRasterFn select_fast_triangle_path(const PipelineState&, const Texture*, ColorFormat) { return nullptr; }

}  // namespace refsplat::detail
