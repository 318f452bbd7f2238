// Primitive setup for the baseline instruction set: the reference and
// scalar tiers, and every tier on a CPU without AVX2 (setup_body_p.h).
#include "raster/fast_paths_p.h"
#include "raster/setup_functions_p.h"
#include "raster/setup_body_p.h"

namespace refsplat::detail {

bool setup_triangle(const Vertex* const v[3], const Vertex& provoking, const PipelineState& st, const Texture* tex,
                    int fb_width, int fb_height, uint32_t state, TriangleSetup& t) {
  return setup_triangle_body(v, provoking, st, tex, fb_width, fb_height, state, t);
}

unsigned setup_triangles(const TriangleInput* tri, int n, int fb_width, int fb_height, TriangleSetup* const* out) {
  return setup_triangles_body(tri, n, fb_width, fb_height, out);
}

bool setup_line(const LineVertex& a, const LineVertex& b, const PipelineState& st, int fb_width, int fb_height,
                uint32_t state, LineSetup& l) {
  return setup_line_body(a, b, st, fb_width, fb_height, state, l);
}

unsigned setup_lines(const LineInput* in, int n, int fb_width, int fb_height, LineSetup* const* out) {
  return setup_lines_body(in, n, fb_width, fb_height, out);
}

bool setup_point(const LineVertex& v, const PipelineState& st, int fb_width, int fb_height, uint32_t state,
                 PointSetup& p) {
  return setup_point_body(v, st, fb_width, fb_height, state, p);
}

namespace {

constexpr SetupFunctions kBaselineSetup{setup_triangle, setup_triangles, setup_line, setup_lines, setup_point};

}  // namespace

const SetupFunctions& setup_functions(RasterPath path) {
#if defined(__x86_64__)
  if (path == RasterPath::Wide && cpu_has_wide()) return kWideSetup;
  if ((path == RasterPath::Simd || path == RasterPath::Wide) && cpu_has_simd()) return kAvx2Setup;
#else
  (void)path;
#endif
  return kBaselineSetup;
}

}  // namespace refsplat::detail
