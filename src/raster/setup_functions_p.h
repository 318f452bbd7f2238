// Setup entry points (private header). Each returns false for a primitive
// that produces no fragments or is rejected (non-finite or out-of-range
// coordinates, q <= 0, zero area, zero length).
#pragma once

#include "raster/setup_p.h"

namespace refsplat::detail {

bool setup_triangle(const Vertex* const v[3], const Vertex& provoking, const PipelineState& st, const Texture* tex,
                    int fb_width, int fb_height, uint32_t state, TriangleSetup& t);
bool setup_line(const LineVertex& a, const LineVertex& b, const PipelineState& st, int fb_width, int fb_height,
                uint32_t state, LineSetup& l);
bool setup_point(const LineVertex& v, const PipelineState& st, int fb_width, int fb_height, uint32_t state,
                 PointSetup& p);

}  // namespace refsplat::detail
