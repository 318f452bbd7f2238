// The wide tier's sixteen-lane polygon clip (polygon16_avx512_p.h) on its
// own: on convex polygons it gives clip_half_plane()'s area bit for bit,
// and it hands a lane back to the scalar clip where a plane cuts the
// polygon more than once (which the line tests never reach: 37 million end
// pixels of the suite's lines took no fallback).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "raster/fast_paths_p.h"
#include "raster/fragment_p.h"
#include "raster/line_coverage_p.h"
#include "raster/simd_target_p.h"
#include "test_util.h"

#if defined(__x86_64__)
#include "raster/avx512_p.h"

REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)
#include "raster/polygon16_avx512_p.h"

namespace {

using refsplat::detail::P2;

struct Plane {
  float kx, ky, k0;
};

// Clips lane k's polygon (the unit square, or `start` if given) by its
// planes[k][0..uses[k]) and returns the areas and the fallback lanes.
unsigned clip16(const P2 (*start)[4], const Plane planes[16][4], const int uses[16], float area[16]) {
  using namespace refsplat::detail;
  Polygon16 p;
  if (start != nullptr)
    for (int i = 0; i < 4; ++i) {
      alignas(64) float x[16], y[16];
      for (int k = 0; k < 16; ++k) x[k] = start[k][i].x, y[k] = start[k][i].y;
      p.x[i] = _mm512_load_ps(x), p.y[i] = _mm512_load_ps(y);
    }
  M fallback = 0;
  for (int c = 0; c < 4; ++c) {
    alignas(64) float kx[16], ky[16], k0[16];
    unsigned on = 0;
    for (int k = 0; k < 16; ++k) {
      kx[k] = planes[k][c].kx, ky[k] = planes[k][c].ky, k0[k] = planes[k][c].k0;
      if (c < uses[k]) on |= 1u << k;
    }
    if (on) p.clip(_mm512_load_ps(kx), _mm512_load_ps(ky), _mm512_load_ps(k0), M(on), fallback);
  }
  _mm512_storeu_ps(area, p.area());
  return fallback;
}

void clamp16(const float in[16], float out[16]) {
  _mm512_storeu_ps(out, refsplat::detail::clamp01_w(_mm512_loadu_ps(in)));
}

}  // namespace

REFSPLAT_TARGET_POP()

namespace {

using refsplat::detail::P2;

// clipped_area()'s steps, scalar: the compacting clip, then the area.
float scalar_area(const P2 start[4], const Plane* planes, int uses) {
  P2 a[12] = {start[0], start[1], start[2], start[3]}, b[12];
  P2 *in = a, *out = b;
  int n = 4;
  for (int c = 0; c < uses; ++c) {
    n = refsplat::detail::clip_half_plane(in, n, out, planes[c].kx, planes[c].ky, planes[c].k0);
    std::swap(in, out);
  }
  return refsplat::detail::clipped_polygon_area(in, n);
}

const P2 kSquare[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// clamp01_w() is two operations whose operand order decides NaN and the
// zeros; no scene reaches those lanes, so they are checked here.
TEST(Polygon16, Clamp01IsTheScalarClampBitForBit) {
  if (!refsplat::detail::cpu_has_wide()) GTEST_SKIP() << "no AVX-512 on this CPU";
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> v = {nan, -nan, 0.0f, -0.0f, inf, -inf, 1e-45f, -1e-45f, 1.0f, std::nextafter(1.0f, 0.0f),
                          std::nextafter(1.0f, 2.0f), 0.5f, -1.0f, 3e38f, -3e38f, 2.0f};
  refsplat::test::Rng rng{77};
  while (v.size() % 16 != 0 || v.size() < 4096) v.push_back(rng.range(-2.0f, 3.0f));
  for (size_t i = 0; i < v.size(); i += 16) {
    float got[16];
    clamp16(v.data() + i, got);
    for (int k = 0; k < 16; ++k)
      ASSERT_EQ(std::bit_cast<uint32_t>(got[k]), std::bit_cast<uint32_t>(refsplat::detail::clamp01(v[i + k])))
          << "clamp01 of " << v[i + k];
  }
}

TEST(Polygon16, ConvexClipsGiveTheScalarAreaBitForBit) {
  if (!refsplat::detail::cpu_has_wide()) GTEST_SKIP() << "no AVX-512 on this CPU";
  refsplat::test::Rng rng{16};
  int compared = 0, empty = 0, partial = 0;
  for (int round = 0; round < 4000; ++round) {
    Plane planes[16][4];
    int uses[16];
    for (int k = 0; k < 16; ++k) {
      uses[k] = int(rng.index(5));
      // A line's planes: +-u across the ends, +-n along the sides, with
      // offsets that cut the square, miss it, or pass a vertex exactly.
      const float ang = rng.coin(0.3) ? float(rng.index(8)) * 0.78539816f + rng.range(-1e-6f, 1e-6f) : rng.range(0, 6.2831853f);
      const float ux = std::cos(ang), uy = std::sin(ang);
      const float kx[4] = {ux, -ux, -uy, uy}, ky[4] = {uy, -uy, ux, -ux};
      for (int c = 0; c < 4; ++c) {
        const float k0 = rng.coin(0.2) ? -float(rng.index(3)) * 0.5f : rng.range(-1.6f, 1.6f);
        planes[k][c] = {kx[c], ky[c], k0};
      }
    }
    float area[16];
    const unsigned fallback = clip16(nullptr, planes, uses, area);
    for (int k = 0; k < 16; ++k) {
      if (fallback >> k & 1u) continue;
      const float want = scalar_area(kSquare, planes[k], uses[k]);
      ++compared;
      empty += want == 0.0f;
      partial += want > 0.0f && want < 1.0f;
      ASSERT_EQ(std::bit_cast<uint32_t>(area[k]), std::bit_cast<uint32_t>(want))
          << "round " << round << " lane " << k << " clips " << uses[k] << ": " << area[k] << " vs " << want;
    }
  }
  EXPECT_GT(compared, 60000);
  EXPECT_GT(empty, 5000);  // the checks reach every outcome
  EXPECT_GT(partial, 8000);
}

TEST(Polygon16, APlaneCuttingTwiceTakesTheScalarClip) {
  if (!refsplat::detail::cpu_has_wide()) GTEST_SKIP() << "no AVX-512 on this CPU";
  // A dart (not convex): x + y >= 0.5 keeps vertices 1 and 3 only, two
  // entries and two exits. Lanes 0-7 get the dart, 8-15 the square.
  P2 start[16][4];
  Plane planes[16][4] = {};
  int uses[16];
  const P2 dart[4] = {{0, 0}, {1, 0}, {0.2f, 0.2f}, {0, 1}};
  for (int k = 0; k < 16; ++k) {
    for (int i = 0; i < 4; ++i) start[k][i] = k < 8 ? dart[i] : kSquare[i];
    planes[k][0] = {1.0f, 1.0f, -0.5f};
    uses[k] = 1;
  }
  float area[16];
  const unsigned fallback = clip16(start, planes, uses, area);
  EXPECT_EQ(fallback, 0x00ffu);
  for (int k = 8; k < 16; ++k) EXPECT_EQ(area[k], scalar_area(kSquare, planes[k], 1));
}

}  // namespace

#endif
