// One row of a smooth line's fragments, computed in bulk (private header):
// the AVX2 row kernel (smooth_line_avx2.cpp) fills it eight pixels at a
// time, and the fast line paths write it out in order. Each fragment is
// what raster_smooth_line() computes for that pixel, bit for bit.
#pragma once

#include "raster/setup_p.h"

namespace refsplat::detail {

constexpr int kSmoothRowChunk = 64;  // pixels per call, a multiple of 8

struct SmoothRowFragments {
  int n = 0;                   // fragments with coverage > 0, left to right
  int x[kSmoothRowChunk];
  float r[kSmoothRowChunk], g[kSmoothRowChunk], b[kSmoothRowChunk], a[kSmoothRowChunk];
  float z[kSmoothRowChunk];
};

// Fragments of pixels lo..hi (hi - lo < kSmoothRowChunk) of row py.
using SmoothRowFn = void (*)(const LineSetup& l, int py, int lo, int hi, SmoothRowFragments& out);

// The AVX2 kernel, or nullptr when the CPU lacks AVX2.
SmoothRowFn select_avx2_smooth_row();

}  // namespace refsplat::detail
