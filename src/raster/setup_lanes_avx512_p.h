// The lane types and operations the wide tier's set-ups in lanes share
// (private header of setup_triangles_avx512.cpp and setup_lines_avx512.cpp):
// eight primitives a group, a lane each, doubles in 512-bit registers and
// floats in 256-bit ones.
//
// Include it only inside a REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)
// region, after every other header: everything here has internal linkage
// and that region's target.
#pragma once

namespace refsplat::detail {
namespace {  // NOLINT: internal linkage, compiled for the including region's ISA

using D = __m512d;   // eight doubles
using F = __m256;    // eight floats
using M = __mmask8;  // a bit a lane

F pick(M m, F a, F b) { return _mm256_mask_blend_ps(m, b, a); }  // m ? a : b
M lt(F a, F b) { return _mm256_cmp_ps_mask(a, b, _CMP_LT_OQ); }

// vertex_color() (setup_body_p.h): v > 0 ? (v < 1 ? v : 1) : 0, NaN -> 0.
F vertex_color(F v) {
  const F zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  return pick(_mm256_cmp_ps_mask(v, zero, _CMP_GT_OQ), pick(lt(v, one), v, one), zero);
}

}  // namespace
}  // namespace refsplat::detail
