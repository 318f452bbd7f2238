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

// A triangle primitive's corners in set-up order and its provoking vertex.
struct TriangleCorners {
  const Vertex* v[3];
  const Vertex* provoking;
};
// A triangle as SetupFunctions::triangles takes it: its corners, its state
// (and the state's index, which its set-up records) and the texture the
// state binds, or null.
struct TriangleInput {
  TriangleCorners corners;
  const PipelineState* st;
  const Texture* tex;
  uint32_t state;
};
// Triangles handed to SetupFunctions::triangles at once, at most.
constexpr int kSetupLanes = 8;
// Triangles tri[0..n) (n <= kSetupLanes), each set up into *out[k] as
// setup_triangle() sets it up: bit k of the result is set when triangle k
// is kept. What a culled triangle's set-up holds is undefined.
unsigned setup_triangles(const TriangleInput* tri, int n, int fb_width, int fb_height, TriangleSetup* const* out);

// A line as SetupFunctions::lines takes it: its two ends, its state and
// the state's index, which its set-up records.
struct LineInput {
  const LineVertex* ends;  // ends[0], ends[1]
  const PipelineState* st;
  uint32_t state;
};
// Lines in[0..n) (n <= kSetupLanes), each set up into *out[k] as
// setup_line() sets it up: bit k of the result is set when line k is kept.
// What a culled line's set-up holds is undefined.
unsigned setup_lines(const LineInput* in, int n, int fb_width, int fb_height, LineSetup* const* out);

// The set-up a tier uses. The baseline functions above serve the reference
// and scalar tiers; the simd and wide tiers take a copy compiled for AVX2
// when the CPU has it (setup_avx2.cpp), and the wide tier sets up its
// triangles and smooth lines eight at a time in AVX-512 lanes
// (setup_triangles_avx512.cpp, setup_lines_avx512.cpp).
// All give the same bits: the reference == fast tests compare them, and
// SetupCopies.* does directly.
struct SetupFunctions {
  bool (*triangle)(const Vertex* const v[3], const Vertex& provoking, const PipelineState& st, const Texture* tex,
                   int fb_width, int fb_height, uint32_t state, TriangleSetup& t);
  unsigned (*triangles)(const TriangleInput* tri, int n, int fb_width, int fb_height, TriangleSetup* const* out);
  bool (*line)(const LineVertex& a, const LineVertex& b, const PipelineState& st, int fb_width, int fb_height,
               uint32_t state, LineSetup& l);
  unsigned (*lines)(const LineInput* in, int n, int fb_width, int fb_height, LineSetup* const* out);
  bool (*point)(const LineVertex& v, const PipelineState& st, int fb_width, int fb_height, uint32_t state,
                PointSetup& p);
};
const SetupFunctions& setup_functions(RasterPath path);
#if defined(__x86_64__)
extern const SetupFunctions kAvx2Setup;  // call only when cpu_has_simd()
extern const SetupFunctions kWideSetup;  // call only when cpu_has_wide()
// SetupFunctions::triangles in AVX-512 lanes (setup_triangles_avx512.cpp).
unsigned setup_triangles_wide(const TriangleInput* tri, int n, int fb_width, int fb_height, TriangleSetup* const* out);
// SetupFunctions::lines in AVX-512 lanes (setup_lines_avx512.cpp).
unsigned setup_lines_wide(const LineInput* in, int n, int fb_width, int fb_height, LineSetup* const* out);
#endif

}  // namespace refsplat::detail
