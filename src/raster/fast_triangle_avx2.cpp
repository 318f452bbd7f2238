// The simd tier's span kernels: fast_triangle_simd_p.h at eight lanes,
// compiled for AVX2 (no FMA: mul and add stay separate).
//
// Only this file's code carries the AVX2 target: every header is included
// before the target region opens, and the kernels have internal linkage, so
// nothing compiled here can leak AVX2 code into callers on other CPUs; they
// are selected only when the CPU reports AVX2 (cpu_has_simd()).
#include <cstdint>
#include <utility>

#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/simd_target_p.h"
#include "raster/texture_sample_p.h"
#include "raster/texture_taps_p.h"
#include "raster/tile_raster_p.h"

#if defined(__x86_64__)

#include <immintrin.h>

REFSPLAT_TARGET_PUSH("avx2")

namespace refsplat::detail {

namespace {

#define OP REFSPLAT_ALWAYS_INLINE static inline

// Eight lanes; a mask is a float vector whose lanes are all ones or zeros.
struct Avx2 {
  static constexpr int W = 8;
  using V = __m256;
  using I = __m256i;
  using M = __m256;

  OP V set1(float v) { return _mm256_set1_ps(v); }
  OP I seti(int v) { return _mm256_set1_epi32(v); }
  OP V iota() { return _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7); }
  OP V add(V a, V b) { return _mm256_add_ps(a, b); }
  OP V sub(V a, V b) { return _mm256_sub_ps(a, b); }
  OP V mul(V a, V b) { return _mm256_mul_ps(a, b); }
  OP V div(V a, V b) { return _mm256_div_ps(a, b); }
  OP V min(V a, V b) { return _mm256_min_ps(a, b); }
  OP V max(V a, V b) { return _mm256_max_ps(a, b); }
  OP V floor(V a) { return _mm256_floor_ps(a); }
  OP V abs(V a) { return _mm256_and_ps(a, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff))); }
  OP I cvtt(V a) { return _mm256_cvttps_epi32(a); }
  OP V cvt(I a) { return _mm256_cvtepi32_ps(a); }
  OP I iadd(I a, I b) { return _mm256_add_epi32(a, b); }
  OP I imul(I a, I b) { return _mm256_mullo_epi32(a, b); }

  OP M lt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  OP M gt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  OP M le(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
  OP V select(M m, V a, V b) { return _mm256_blendv_ps(b, a, m); }
  OP M both(M a, M b) { return _mm256_and_ps(a, b); }
  OP M either(M a, M b) { return _mm256_or_ps(a, b); }
  OP M but(M a, M b) { return _mm256_andnot_ps(b, a); }
  OP bool none(M m) { return _mm256_movemask_ps(m) == 0; }
  OP bool all(M m) { return _mm256_movemask_ps(m) == 0xff; }
  OP M first(int valid) {
    return _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(valid), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)));
  }
  OP V load(const float* p, M m, bool full) {
    return full ? _mm256_loadu_ps(p) : _mm256_maskload_ps(p, _mm256_castps_si256(m));
  }
  OP void store(float* p, M m, V v, bool full) {
    if (full)
      _mm256_storeu_ps(p, v);
    else
      _mm256_maskstore_ps(p, _mm256_castps_si256(m), v);
  }
  // v with the lanes of m loaded from p (the others are not read).
  OP V load_into(V v, const float* p, M m) { return _mm256_blendv_ps(v, _mm256_maskload_ps(p, _mm256_castps_si256(m)), m); }

  static void transpose8(V r[8]) {
    const V t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
    const V t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
    const V t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
    const V t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
    const V s0 = _mm256_shuffle_ps(t0, t2, 0x44), s1 = _mm256_shuffle_ps(t0, t2, 0xee);
    const V s2 = _mm256_shuffle_ps(t1, t3, 0x44), s3 = _mm256_shuffle_ps(t1, t3, 0xee);
    const V s4 = _mm256_shuffle_ps(t4, t6, 0x44), s5 = _mm256_shuffle_ps(t4, t6, 0xee);
    const V s6 = _mm256_shuffle_ps(t5, t7, 0x44), s7 = _mm256_shuffle_ps(t5, t7, 0xee);
    r[0] = _mm256_permute2f128_ps(s0, s4, 0x20);
    r[1] = _mm256_permute2f128_ps(s1, s5, 0x20);
    r[2] = _mm256_permute2f128_ps(s2, s6, 0x20);
    r[3] = _mm256_permute2f128_ps(s3, s7, 0x20);
    r[4] = _mm256_permute2f128_ps(s0, s4, 0x31);
    r[5] = _mm256_permute2f128_ps(s1, s5, 0x31);
    r[6] = _mm256_permute2f128_ps(s2, s6, 0x31);
    r[7] = _mm256_permute2f128_ps(s3, s7, 0x31);
  }
  // One 32-byte load per pixel (lanes past the span load pixel 0's entry),
  // transposed 8x8.
  OP void load_taps(const float* data_l, const int* off_l, const float* data_r, const int* off_r, int left, int valid,
                    V e[8]) {
    for (int k = 0; k < 8; ++k) {
      const int j = k < valid ? k : 0;
      e[k] = _mm256_loadu_ps(j < left ? data_l + off_l[j] : data_r + off_r[j]);
    }
    transpose8(e);
  }
  // The same for offsets in a register, every lane's own (each lane's
  // entry is in the table, wrapped: lanes past the span are never stored).
  // Taking them out of the register spares the loads' wait on a store.
  OP void load_taps(const float* data, I off, V e[8]) {
    const __m128i lo = _mm256_castsi256_si128(off), hi = _mm256_extracti128_si256(off, 1);
    e[0] = _mm256_loadu_ps(data + _mm_cvtsi128_si32(lo));
    e[1] = _mm256_loadu_ps(data + _mm_extract_epi32(lo, 1));
    e[2] = _mm256_loadu_ps(data + _mm_extract_epi32(lo, 2));
    e[3] = _mm256_loadu_ps(data + _mm_extract_epi32(lo, 3));
    e[4] = _mm256_loadu_ps(data + _mm_cvtsi128_si32(hi));
    e[5] = _mm256_loadu_ps(data + _mm_extract_epi32(hi, 1));
    e[6] = _mm256_loadu_ps(data + _mm_extract_epi32(hi, 2));
    e[7] = _mm256_loadu_ps(data + _mm_extract_epi32(hi, 3));
    transpose8(e);
  }

  // The destination bytes of a group as eight ints (zero past the span).
  OP I load_u8(const uint8_t* p, int valid) {
    if (valid == 8) return _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)));
    alignas(32) int dst[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (int l = 0; l < valid; ++l) dst[l] = p[l];
    return _mm256_load_si256(reinterpret_cast<const __m256i*>(dst));
  }
  // result (0..255) where pass, old elsewhere. A whole group belongs to the
  // span, so its failing lanes write their old bytes back; a partial group
  // moves its bytes one lane at a time.
  OP void store_u8(uint8_t* p, I old, I result, M pass, int valid) {
    if (valid == 8) {
      const __m256i merged = _mm256_blendv_epi8(old, result, _mm256_castps_si256(pass));
      const __m128i w16 = _mm_packus_epi32(_mm256_castsi256_si128(merged), _mm256_extracti128_si256(merged, 1));
      _mm_storel_epi64(reinterpret_cast<__m128i*>(p), _mm_packus_epi16(w16, w16));
      return;
    }
    alignas(32) int flags[8], bytes[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(flags), _mm256_castps_si256(pass));
    _mm256_store_si256(reinterpret_cast<__m256i*>(bytes), result);
    for (int l = 0; l < valid; ++l)
      if (flags[l]) p[l] = uint8_t(bytes[l]);
  }
};

#undef OP

}  // namespace

}  // namespace refsplat::detail

#include "raster/fast_triangle_simd_p.h"  // the kernels, for Avx2

constinit const refsplat::detail::TriangleKernels refsplat::detail::kSimdTriangleKernels =
    make_simd_table<Avx2>(std::make_index_sequence<kTriangleKeys>{});
constinit const refsplat::detail::QuadKernels refsplat::detail::kSimdQuadKernels =
    make_simd_quad_table<Avx2>(std::make_index_sequence<kTriangleKeys>{});

REFSPLAT_TARGET_POP()

#else  // not x86-64: no AVX2 kernels; every entry empty, so the scalar tier draws (the same bytes)

namespace refsplat::detail {

constinit const TriangleKernels kSimdTriangleKernels{};
constinit const QuadKernels kSimdQuadKernels{};

}  // namespace refsplat::detail

#endif
