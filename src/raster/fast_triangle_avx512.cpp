// The wide tier's span kernels: fast_triangle_simd_p.h at sixteen lanes,
// compiled for AVX-512 (F, BW, DQ, VL; no FMA: mul and add stay separate).
// A splat's rows of up to 16 pixels take one group instead of two, masks are
// registers and masked loads and stores are single instructions.
//
// As in fast_triangle_avx2.cpp, every header is included before the target
// region opens and the kernels have internal linkage; they are selected
// only when the CPU reports the four extensions (cpu_has_wide()).
#include <cstdint>
#include <utility>

#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/simd_target_p.h"
#include "raster/texture_sample_p.h"
#include "raster/texture_taps_p.h"
#include "raster/tile_raster_p.h"

#if defined(__x86_64__)

#include "raster/avx512_p.h"

REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)

namespace refsplat::detail {

namespace {

#define OP REFSPLAT_ALWAYS_INLINE static inline

// Sixteen lanes; a mask is a mask register, one bit per lane.
struct Avx512 {
  static constexpr int W = 16;
  using V = __m512;
  using I = __m512i;
  using M = __mmask16;

  OP V set1(float v) { return _mm512_set1_ps(v); }
  OP I seti(int v) { return _mm512_set1_epi32(v); }
  OP V iota() { return _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15); }
  OP V add(V a, V b) { return _mm512_add_ps(a, b); }
  OP V sub(V a, V b) { return _mm512_sub_ps(a, b); }
  OP V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  OP V div(V a, V b) { return _mm512_div_ps(a, b); }
  OP V min(V a, V b) { return _mm512_min_ps(a, b); }
  OP V max(V a, V b) { return _mm512_max_ps(a, b); }
  OP V floor(V a) { return _mm512_roundscale_ps(a, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }
  OP V abs(V a) { return _mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(a), _mm512_set1_epi32(0x7fffffff))); }
  OP I cvtt(V a) { return _mm512_cvttps_epi32(a); }
  OP V cvt(I a) { return _mm512_cvtepi32_ps(a); }
  OP I iadd(I a, I b) { return _mm512_add_epi32(a, b); }
  OP I imul(I a, I b) { return _mm512_mullo_epi32(a, b); }

  OP M lt(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
  OP M gt(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
  OP M le(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LE_OQ); }
  OP V select(M m, V a, V b) { return _mm512_mask_blend_ps(m, b, a); }
  OP M both(M a, M b) { return M(a & b); }
  OP M either(M a, M b) { return M(a | b); }
  OP M but(M a, M b) { return M(a & ~b); }
  OP bool none(M m) { return m == 0; }
  OP bool all(M m) { return m == 0xffff; }
  OP M first(int valid) { return M((1u << valid) - 1u); }  // valid in 0..16
  OP V load(const float* p, M m, bool full) { return full ? _mm512_loadu_ps(p) : _mm512_maskz_loadu_ps(m, p); }
  OP void store(float* p, M m, V v, bool full) {
    if (full)
      _mm512_storeu_ps(p, v);
    else
      _mm512_mask_storeu_ps(p, m, v);
  }
  // v with the lanes of m loaded from p (the others are not read).
  OP V load_into(V v, const float* p, M m) { return _mm512_mask_loadu_ps(v, m, p); }

  // One 32-byte load per pixel (lanes past the span load pixel 0's entry):
  // pixels k and k + 8 share a register, the 128-bit lanes are transposed
  // 4x4 as in the eight-lane kernel, and one two-source permute per output
  // puts the sixteen pixels in order.
  OP void load_taps(const float* data_l, const int* off_l, const float* data_r, const int* off_r, int left, int valid,
                    V e[8]) {
    const auto entry = [&](int k) {
      const int j = k < valid ? k : 0;
      return j < left ? data_l + off_l[j] : data_r + off_r[j];
    };
    V r[8];
    for (int k = 0; k < 8; ++k) {
      const __m256 lo = _mm256_loadu_ps(entry(k));
      const __m256 hi = _mm256_loadu_ps(entry(k + 8));
      r[k] = _mm512_insertf32x8(_mm512_castps256_ps512(lo), hi, 1);
    }
    transpose_taps(r, e);
  }
  // The same for offsets in a register, every lane's own (each lane's
  // entry is in the table, wrapped: lanes past the span are never stored).
  // Taking them out of the register spares the loads' wait on a store.
  OP void load_taps(const float* data, I off, V e[8]) {
    const __m128i q[4] = {_mm512_castsi512_si128(off), _mm512_extracti32x4_epi32(off, 1),
                          _mm512_extracti32x4_epi32(off, 2), _mm512_extracti32x4_epi32(off, 3)};
    const V r[8] = {tap_pair<0>(data, q), tap_pair<1>(data, q), tap_pair<2>(data, q), tap_pair<3>(data, q),
                    tap_pair<4>(data, q), tap_pair<5>(data, q), tap_pair<6>(data, q), tap_pair<7>(data, q)};
    transpose_taps(r, e);
  }
  // Pixels K and K + 8 (_mm_extract_epi32 takes a constant lane).
  template <int K>
  OP V tap_pair(const float* data, const __m128i q[4]) {
    const __m256 lo = _mm256_loadu_ps(data + _mm_extract_epi32(q[K / 4], K % 4));
    const __m256 hi = _mm256_loadu_ps(data + _mm_extract_epi32(q[2 + K / 4], K % 4));
    return _mm512_insertf32x8(_mm512_castps256_ps512(lo), hi, 1);
  }
  OP void transpose_taps(const V r[8], V e[8]) {
    const V t0 = _mm512_unpacklo_ps(r[0], r[1]), t1 = _mm512_unpackhi_ps(r[0], r[1]);
    const V t2 = _mm512_unpacklo_ps(r[2], r[3]), t3 = _mm512_unpackhi_ps(r[2], r[3]);
    const V t4 = _mm512_unpacklo_ps(r[4], r[5]), t5 = _mm512_unpackhi_ps(r[4], r[5]);
    const V t6 = _mm512_unpacklo_ps(r[6], r[7]), t7 = _mm512_unpackhi_ps(r[6], r[7]);
    const V s0 = _mm512_shuffle_ps(t0, t2, 0x44), s1 = _mm512_shuffle_ps(t0, t2, 0xee);
    const V s2 = _mm512_shuffle_ps(t1, t3, 0x44), s3 = _mm512_shuffle_ps(t1, t3, 0xee);
    const V s4 = _mm512_shuffle_ps(t4, t6, 0x44), s5 = _mm512_shuffle_ps(t4, t6, 0xee);
    const V s6 = _mm512_shuffle_ps(t5, t7, 0x44), s7 = _mm512_shuffle_ps(t5, t7, 0xee);
    // s0's 128-bit lanes: value 0 of pixels 0-3, value 4 of 0-3, value 0 of
    // 8-11, value 4 of 8-11; s4 the same for pixels 4-7 and 12-15.
    const I even = _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 8, 9, 10, 11, 24, 25, 26, 27);
    const I odd = _mm512_setr_epi32(4, 5, 6, 7, 20, 21, 22, 23, 12, 13, 14, 15, 28, 29, 30, 31);
    e[0] = _mm512_permutex2var_ps(s0, even, s4);
    e[1] = _mm512_permutex2var_ps(s1, even, s5);
    e[2] = _mm512_permutex2var_ps(s2, even, s6);
    e[3] = _mm512_permutex2var_ps(s3, even, s7);
    e[4] = _mm512_permutex2var_ps(s0, odd, s4);
    e[5] = _mm512_permutex2var_ps(s1, odd, s5);
    e[6] = _mm512_permutex2var_ps(s2, odd, s6);
    e[7] = _mm512_permutex2var_ps(s3, odd, s7);
  }

  // The destination bytes of a group as sixteen ints (zero past the span).
  OP I load_u8(const uint8_t* p, int valid) {
    const __m128i b = valid == 16 ? _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)) : _mm_maskz_loadu_epi8(first(valid), p);
    return _mm512_cvtepu8_epi32(b);
  }
  // result (0..255, so the narrowing is exact) where pass; other bytes untouched.
  OP void store_u8(uint8_t* p, I /*old*/, I result, M pass, int /*valid*/) {
    _mm_mask_storeu_epi8(p, pass, _mm512_cvtepi32_epi8(result));
  }
};

#undef OP

}  // namespace

}  // namespace refsplat::detail

#include "raster/fast_triangle_simd_p.h"  // the kernels, for Avx512

constinit const refsplat::detail::TriangleKernels refsplat::detail::kWideTriangleKernels =
    make_simd_table<Avx512>(std::make_index_sequence<kTriangleKeys>{});
constinit const refsplat::detail::QuadKernels refsplat::detail::kWideQuadKernels =
    make_simd_quad_table<Avx512>(std::make_index_sequence<kTriangleKeys>{});

REFSPLAT_TARGET_POP()

#else  // not x86-64: no AVX-512 kernels; every entry empty, so the simd or scalar tier draws (the same bytes)

namespace refsplat::detail {

constinit const TriangleKernels kWideTriangleKernels{};
constinit const QuadKernels kWideQuadKernels{};

}  // namespace refsplat::detail

#endif
