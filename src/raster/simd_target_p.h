// Code compiled for one instruction set inside a file built for the
// baseline (private header). REFSPLAT_TARGET_PUSH("avx2") ... POP() gives
// every function declared between them that target, under GCC and Clang:
// the project is built without -mavx2, so that only the kernels selected at
// run time (cpu_has_simd(), cpu_has_wide()) carry wider instructions.
// Include every header before the region opens: a header's inline function
// declared inside it would be compiled for the region's target and could be
// merged into callers on CPUs that lack it.
#pragma once

#include "util/sanitizers.h"

#define REFSPLAT_PRAGMA(x) _Pragma(#x)
#if defined(__clang__)
#define REFSPLAT_TARGET_PUSH(isa) REFSPLAT_PRAGMA(clang attribute push(__attribute__((target(isa))), apply_to = function))
#define REFSPLAT_TARGET_POP() REFSPLAT_PRAGMA(clang attribute pop)
#else
#define REFSPLAT_TARGET_PUSH(isa) REFSPLAT_PRAGMA(GCC push_options) REFSPLAT_PRAGMA(GCC target(isa))
#define REFSPLAT_TARGET_POP() REFSPLAT_PRAGMA(GCC pop_options)
#endif

// REFSPLAT_ALWAYS_INLINE: the kernels' lane operations and steps are forced
// inline, as the release kernels were measured. Sanitizer builds leave the
// choice to the compiler: forced into each of its 30 instantiations, the
// instrumented wide smooth-line kernel took clang over 40 minutes to compile
// (8 s without). Inlining changes no result: the kernels are built without
// contraction or fast-math, so the bytes are the same either way.
#if defined(REFSPLAT_ADDRESS_SANITIZER) || defined(REFSPLAT_THREAD_SANITIZER)
#define REFSPLAT_ALWAYS_INLINE
#else
#define REFSPLAT_ALWAYS_INLINE [[gnu::always_inline]]
#endif
