// Which sanitizer a translation unit is compiled under, for GCC (which
// defines __SANITIZE_*__) and Clang (which answers __has_feature). The few
// places that behave differently under one say why where they use it:
// the bulk allocator keeps no freed blocks under AddressSanitizer, and the
// kernels do not force inlining in either build (raster/simd_target_p.h).
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define REFSPLAT_ADDRESS_SANITIZER 1
#endif
#if defined(__SANITIZE_THREAD__)
#define REFSPLAT_THREAD_SANITIZER 1
#endif
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REFSPLAT_ADDRESS_SANITIZER 1
#endif
#if __has_feature(thread_sanitizer)
#define REFSPLAT_THREAD_SANITIZER 1
#endif
#endif

namespace refsplat {

#if defined(REFSPLAT_ADDRESS_SANITIZER)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace refsplat
