// <immintrin.h> and the target string for the AVX-512 files of the wide
// tier (private header; x86-64 only). Include it after every other header
// and open the region with REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)
// (simd_target_p.h).
#pragma once

#if !defined(__clang__)
// GCC 12's AVX-512 intrinsics start from _mm512_undefined_*() and trip a
// false -Wmaybe-uninitialized (GCC bug 105593, fixed in GCC 13), and a
// false -Wuninitialized where a lane header is inlined into a test's own
// function. Ignored for the rest of the including file, which holds only
// the kernels (or a test of them).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <immintrin.h>

// F for the 512-bit registers and masks, BW for byte masks, DQ for
// fpclass and 64-bit lanes, VL for the same at 128 and 256 bits; no FMA.
#define REFSPLAT_AVX512_TARGET "avx2,avx512f,avx512bw,avx512dq,avx512vl"
