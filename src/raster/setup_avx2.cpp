// Primitive setup compiled for AVX2, for the simd and wide tiers on CPUs
// that have it (setup_functions()). The same source as setup.cpp's
// (setup_body_p.h), so the same bits; measured in docs/performance.md.
// Every header is included before the target region opens, and the bodies
// have internal linkage, so no AVX2 code reaches callers on other CPUs.
#include <algorithm>
#include <cmath>

#include "raster/fast_paths_p.h"
#include "raster/setup_functions_p.h"
#include "raster/setup_p.h"
#include "raster/simd_target_p.h"

#if defined(__x86_64__)

REFSPLAT_TARGET_PUSH("avx2")

#include "raster/setup_body_p.h"

namespace refsplat::detail {

namespace {

bool setup_triangle_avx2(const Vertex* const v[3], const Vertex& provoking, const PipelineState& st,
                         const Texture* tex, int fb_width, int fb_height, uint32_t state, TriangleSetup& t) {
  return setup_triangle_body(v, provoking, st, tex, fb_width, fb_height, state, t);
}

bool setup_line_avx2(const LineVertex& a, const LineVertex& b, const PipelineState& st, int fb_width, int fb_height,
                     uint32_t state, LineSetup& l) {
  return setup_line_body(a, b, st, fb_width, fb_height, state, l);
}

bool setup_point_avx2(const LineVertex& v, const PipelineState& st, int fb_width, int fb_height, uint32_t state,
                      PointSetup& p) {
  return setup_point_body(v, st, fb_width, fb_height, state, p);
}

}  // namespace

const SetupFunctions kAvx2Setup{setup_triangle_avx2, setup_line_avx2, setup_point_avx2};

}  // namespace refsplat::detail

REFSPLAT_TARGET_POP()

#endif  // __x86_64__
