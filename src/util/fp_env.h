// One floating-point environment for every thread that computes pixels:
// round to nearest, no flush-to-zero, no denormals-are-zero. TBB workers do
// not promise to inherit the caller's MXCSR, so every task sets it.
#pragma once

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif
#include <cfenv>

namespace refsplat {

inline void enforce_fp_environment() {
#if defined(__SSE__) || defined(__x86_64__)
  // 0x1f80: all exceptions masked, round to nearest, FTZ and DAZ off.
  if (_mm_getcsr() != 0x1f80u) _mm_setcsr(0x1f80u);
#else
  std::fesetround(FE_TONEAREST);
#endif
}

}  // namespace refsplat
