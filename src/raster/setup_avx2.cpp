// Primitive setup compiled for AVX2, for the simd and wide tiers on CPUs
// that have it (setup_functions()). The same source as setup.cpp's
// (setup_body_p.h), so the same bits; measured in docs/performance.md. The
// wide tier's set differs only in its triangles and lines in lanes
// (setup_triangles_avx512.cpp, setup_lines_avx512.cpp).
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

const SetupFunctions kAvx2Setup{setup_triangle_body, setup_triangles_body, setup_line_body, setup_lines_body,
                                setup_point_body};
const SetupFunctions kWideSetup{setup_triangle_body, setup_triangles_wide, setup_line_body, setup_lines_wide,
                                setup_point_body};

}  // namespace refsplat::detail

REFSPLAT_TARGET_POP()

#endif  // __x86_64__
