// Setup entry points (private header). Each returns false for a primitive
// that produces no fragments or is rejected (non-finite or out-of-range
// coordinates, q <= 0, zero area, zero length).
#pragma once

#include "raster/renderer.h"
#include "raster/setup_p.h"

namespace refsplat::detail {

bool setup_triangle(const Vertex* const v[3], const Vertex& provoking, const PipelineState& st, const Texture* tex,
                    int fb_width, int fb_height, uint32_t state, TriangleSetup& t);
bool setup_line(const LineVertex& a, const LineVertex& b, const PipelineState& st, int fb_width, int fb_height,
                uint32_t state, LineSetup& l);
bool setup_point(const LineVertex& v, const PipelineState& st, int fb_width, int fb_height, uint32_t state,
                 PointSetup& p);

// The set-up a tier uses. The baseline functions above serve the reference
// and scalar tiers; the simd and wide tiers take a copy compiled for AVX2
// when the CPU has it (setup_avx2.cpp). Both give the same bits: the
// reference == fast tests compare the two, and SetupCopies.* does directly.
struct SetupFunctions {
  bool (*triangle)(const Vertex* const v[3], const Vertex& provoking, const PipelineState& st, const Texture* tex,
                   int fb_width, int fb_height, uint32_t state, TriangleSetup& t);
  bool (*line)(const LineVertex& a, const LineVertex& b, const PipelineState& st, int fb_width, int fb_height,
               uint32_t state, LineSetup& l);
  bool (*point)(const LineVertex& v, const PipelineState& st, int fb_width, int fb_height, uint32_t state,
                PointSetup& p);
};
const SetupFunctions& setup_functions(RasterPath path);
#if defined(__x86_64__)
extern const SetupFunctions kAvx2Setup;  // call only when cpu_has_simd()
#endif

}  // namespace refsplat::detail
