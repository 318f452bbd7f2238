// The two compiled copies of primitive set-up (setup_body_p.h): the
// baseline one the reference and scalar tiers use, and the AVX2 one of the
// simd and wide tiers. The image tests compare the tiers only where a
// difference reaches a pixel; this compares every byte each copy writes,
// on values no scene makes as well (signed zeros, denormals, the edge of
// the coordinate range, NaN and infinity, q at zero and below).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "raster/setup_functions_p.h"
#include "raster/texture.h"
#include "test_util.h"

namespace {

using refsplat::LineVertex;
using refsplat::PipelineState;
using refsplat::Vertex;
using refsplat::detail::SetupFunctions;

// A coordinate: mostly ordinary, sometimes one that sits on a rounding or
// range boundary.
float coordinate(refsplat::test::Rng& rng) {
  const float inf = std::numeric_limits<float>::infinity();
  switch (rng.index(12)) {
    case 0: return std::floor(rng.range(-40.0f, 300.0f));
    case 1: return std::floor(rng.range(-40.0f, 300.0f)) + 0.5f;
    case 2: return rng.coin() ? 0.0f : -0.0f;
    case 3: return rng.coin() ? 1e-40f : -1e-40f;
    case 4: return (rng.coin() ? 1.0f : -1.0f) * rng.range(32760.0f, 32768.5f);
    case 5: return rng.coin(0.5) ? std::nanf("") : (rng.coin() ? inf : -inf);
    case 6: return std::floor(rng.range(-40.0f, 300.0f)) + 1.0f / 512.0f * float(rng.index(3) - 1);
    default: return rng.range(-40.0f, 300.0f);
  }
}

float colour(refsplat::test::Rng& rng) {
  if (rng.coin(0.05)) return std::nanf("");
  return rng.range(-0.5f, 1.5f);
}

PipelineState random_state(refsplat::test::Rng& rng) {
  PipelineState st;
  st.line_smooth = rng.coin();
  st.line_width = rng.coin(0.4) ? 1.0f : rng.range(0.0f, 12.0f);
  st.point_size = rng.coin(0.4) ? 1.0f : rng.range(0.0f, 12.0f);
  st.shade_model = rng.coin(0.3) ? refsplat::ShadeModel::Flat : refsplat::ShadeModel::Smooth;
  st.texture_enable = rng.coin(0.7);
  st.min_filter = rng.coin() ? refsplat::TexFilter::Linear : refsplat::TexFilter::Nearest;
  st.mag_filter = rng.coin() ? refsplat::TexFilter::Linear : refsplat::TexFilter::Nearest;
  return st;
}

// A triangle's three corners and a provoking vertex: splat-sized half the
// time, affine (one q) half the time, with one colour in a share
// `constant` of them (the constant-colour planes).
void random_triangle(refsplat::test::Rng& rng, Vertex tv[4], double constant) {
  const bool affine = rng.coin(0.5);
  const float q0 = rng.range(0.05f, 3.0f);
  for (int i = 0; i < 4; ++i) {
    Vertex& v = tv[i];
    v = {coordinate(rng), coordinate(rng), rng.range(-0.1f, 1.1f), affine ? q0 : rng.range(0.05f, 3.0f),
         colour(rng), colour(rng), colour(rng), colour(rng), rng.range(-2.0f, 3.0f), rng.range(-2.0f, 3.0f)};
    if (rng.coin(0.03)) v.q = rng.coin() ? 0.0f : -rng.range(0.0f, 1.0f);
    if (rng.coin(0.02)) (rng.coin() ? v.s : v.t) = rng.coin() ? std::nanf("") : std::numeric_limits<float>::infinity();
  }
  if (rng.coin(0.5)) {  // a splat-sized triangle
    for (int i = 1; i < 3; ++i) tv[i].x = tv[0].x + rng.range(-4.0f, 4.0f), tv[i].y = tv[0].y + rng.range(-4.0f, 4.0f);
  }
  if (rng.coin(0.05)) tv[2] = tv[1];
  if (rng.coin(constant)) {
    for (int i = 1; i < 3; ++i) tv[i].r = tv[0].r, tv[i].g = tv[0].g, tv[i].b = tv[0].b, tv[i].a = tv[0].a;
  }
}

// Both copies start from the same zeroed bytes, so padding compares equal.
template <class Setup, class Call>
void expect_same_bytes(Call call, const SetupFunctions& base, const SetupFunctions& wide, const std::string& what) {
  Setup a, b;
  std::memset(static_cast<void*>(&a), 0, sizeof a);
  std::memset(static_cast<void*>(&b), 0, sizeof b);
  const bool kept_a = call(base, a), kept_b = call(wide, b);
  ASSERT_EQ(kept_a, kept_b) << what;
  ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << (kept_a ? " (kept)" : " (dropped)");
}

TEST(SetupCopies, EveryTierGetsTheSameBytes) {
  const SetupFunctions& base = refsplat::detail::setup_functions(refsplat::RasterPath::Reference);
  const SetupFunctions& wide = refsplat::detail::setup_functions(refsplat::RasterPath::Wide);
  if (&base == &wide) GTEST_SKIP() << "one set-up copy on this CPU";
  EXPECT_EQ(refsplat::detail::setup_functions(refsplat::RasterPath::Simd).triangle, wide.triangle);
  EXPECT_EQ(&refsplat::detail::setup_functions(refsplat::RasterPath::Scalar), &base);

  const refsplat::Texture tex = refsplat::Texture::from_f32(refsplat::TexFormat::Luminance, 32, 16,
                                                            std::vector<float>(32 * 16, 0.5f));
  refsplat::test::Rng rng{2024};
  int lines_kept = 0, triangles_kept = 0, points_kept = 0;
  for (int round = 0; round < 100000 && !HasFailure(); ++round) {
    const PipelineState st = random_state(rng);
    const int w = 1 + rng.index(400), h = 1 + rng.index(400);
    const std::string what = "round " + std::to_string(round);

    LineVertex lv[2];
    for (LineVertex& v : lv) v = {coordinate(rng), coordinate(rng), rng.range(-0.1f, 1.1f),
                                  colour(rng), colour(rng), colour(rng), colour(rng)};
    // Short lines as a line bundle's, from one end's neighbourhood.
    if (rng.coin(0.5)) lv[1].x = lv[0].x + rng.range(-3.0f, 3.0f), lv[1].y = lv[0].y + rng.range(-3.0f, 3.0f);
    if (rng.coin(0.05)) lv[1] = lv[0];
    expect_same_bytes<refsplat::detail::LineSetup>(
        [&](const SetupFunctions& f, auto& l) {
          const bool kept = f.line(lv[0], lv[1], st, w, h, 7, l);
          lines_kept += kept && &f == &base;
          return kept;
        },
        base, wide, what + " line");
    expect_same_bytes<refsplat::detail::PointSetup>(
        [&](const SetupFunctions& f, auto& p) {
          const bool kept = f.point(lv[0], st, w, h, 7, p);
          points_kept += kept && &f == &base;
          return kept;
        },
        base, wide, what + " point");

    Vertex tv[4];
    random_triangle(rng, tv, 0.3);
    const Vertex* v[3] = {&tv[0], &tv[1], &tv[2]};
    const refsplat::Texture* t = rng.coin(0.8) ? &tex : nullptr;
    expect_same_bytes<refsplat::detail::TriangleSetup>(
        [&](const SetupFunctions& f, auto& s) {
          const bool kept = f.triangle(v, tv[3], st, t, w, h, 7, s);
          triangles_kept += kept && &f == &base;
          return kept;
        },
        base, wide, what + " triangle");
  }
  // Enough of each kept to have compared the planes and bounds, not only
  // the rejections.
  EXPECT_GT(lines_kept, 30000);
  EXPECT_GT(points_kept, 20000);
  EXPECT_GT(triangles_kept, 24000);
}

// The groups of the lane tests below: for each tier's SetupFunctions,
// 20,000 groups of 1 to kSetupLanes primitives, each with a framebuffer
// size and three random states; group(tier, n, w, h, states, what) builds
// one, sets it up and compares. Returns the groups made.
template <class Group>
int for_each_group(refsplat::test::Rng& rng, Group group) {
  int groups = 0;
  for (const refsplat::RasterPath path : {refsplat::RasterPath::Reference, refsplat::RasterPath::Simd,
                                          refsplat::RasterPath::Wide}) {
    const SetupFunctions& tier = refsplat::detail::setup_functions(path);
    for (int round = 0; round < 20000 && !::testing::Test::HasFailure(); ++round) {
      const int n = 1 + rng.index(refsplat::detail::kSetupLanes);
      const int w = 1 + rng.index(400), h = 1 + rng.index(400);
      PipelineState states[3];
      for (PipelineState& st : states) st = random_state(rng);
      group(tier, n, w, h, states, std::string(refsplat::to_string(path)) + " round " + std::to_string(round));
      ++groups;
    }
  }
  return groups;
}

// One group's set-ups in lanes (`kept`, got[0..n)) against the baseline
// copy's one at a time (want_one(k, setup) sets up primitive k): the same
// primitives kept and the same bytes (both from zeroed bytes, so padding
// compares equal). Returns how many were kept.
template <class Setup, class WantOne>
int expect_lanes_match(unsigned kept, int n, const Setup* got, WantOne want_one, const std::string& what) {
  EXPECT_EQ(kept >> n, 0u) << what;
  int count = 0;
  for (int k = 0; k < n; ++k) {
    Setup want;
    std::memset(static_cast<void*>(&want), 0, sizeof want);
    const bool want_kept = want_one(k, want);
    const std::string lane = what + " lane " + std::to_string(k) + " of " + std::to_string(n);
    EXPECT_EQ(((kept >> k) & 1) != 0, want_kept) << lane;
    if (want_kept) {
      EXPECT_EQ(std::memcmp(&got[k], &want, sizeof want), 0) << lane;
    }
    count += want_kept;
  }
  return count;
}

// SetupFunctions::triangles, eight triangles at a time (the wide tier's in
// AVX-512 lanes), against the baseline copy's setup_triangle() one by one.
// The lanes' states differ, as a noise-splat DrawList's do, and some lanes'
// shading or texturing differs from the first lane's (they go to the
// scalar copy).
TEST(SetupCopies, TrianglesInLanesAreTheScalarSetUps) {
  using refsplat::detail::kSetupLanes;
  using refsplat::detail::TriangleInput;
  using refsplat::detail::TriangleSetup;
  const SetupFunctions& base = refsplat::detail::setup_functions(refsplat::RasterPath::Reference);
  const refsplat::Texture textures[2] = {
      refsplat::Texture::from_f32(refsplat::TexFormat::Luminance, 32, 16, std::vector<float>(32 * 16, 0.5f)),
      refsplat::Texture::from_f32(refsplat::TexFormat::Luminance, 8, 64, std::vector<float>(8 * 64, 0.5f))};
  refsplat::test::Rng rng{2026};
  int kept_in_lanes = 0;
  const int groups = for_each_group(rng, [&](const SetupFunctions& tier, int n, int w, int h, PipelineState* states,
                                             const std::string& what) {
    if (rng.coin(0.7)) {  // mostly alike in shading and texturing
      for (int s = 1; s < 3; ++s)
        states[s].shade_model = states[0].shade_model, states[s].texture_enable = states[0].texture_enable;
    }
    Vertex tv[kSetupLanes][4];
    TriangleInput in[kSetupLanes];
    TriangleSetup got[kSetupLanes];
    TriangleSetup* out[kSetupLanes];
    for (int k = 0; k < n; ++k) {
      random_triangle(rng, tv[k], 0.7);
      const uint32_t s = uint32_t(rng.index(3));
      const refsplat::Texture* tex = rng.coin(0.9) ? &textures[rng.index(2)] : nullptr;
      in[k] = {{{&tv[k][0], &tv[k][1], &tv[k][2]}, &tv[k][3]}, &states[s], tex, 7 + s};
      std::memset(static_cast<void*>(&got[k]), 0, sizeof got[k]);
      out[k] = &got[k];
    }
    const unsigned kept = tier.triangles(in, n, w, h, out);
    kept_in_lanes += expect_lanes_match(kept, n, got, [&](int k, TriangleSetup& want) {
      const TriangleInput& t = in[k];
      return base.triangle(t.corners.v, *t.corners.provoking, *t.st, t.tex, w, h, t.state, want);
    }, what);
  });
  EXPECT_EQ(groups, 60000);
  EXPECT_GT(kept_in_lanes, 60000);  // the planes and bounds compared, not only the rejections
}

// SetupFunctions::lines, eight lines at a time (the wide tier's smooth
// lines in AVX-512 lanes), against the baseline copy's setup_line() one by
// one. Each lane has its own state (width, shading, smooth or aliased:
// aliased lanes go to the scalar copy).
TEST(SetupCopies, LinesInLanesAreTheScalarSetUps) {
  using refsplat::detail::kSetupLanes;
  using refsplat::detail::LineInput;
  using refsplat::detail::LineSetup;
  const SetupFunctions& base = refsplat::detail::setup_functions(refsplat::RasterPath::Reference);
  refsplat::test::Rng rng{2512};
  int kept_in_lanes = 0;
  const int groups = for_each_group(rng, [&](const SetupFunctions& tier, int n, int w, int h, PipelineState* states,
                                             const std::string& what) {
    if (rng.coin(0.7)) {
      for (int s = 0; s < 3; ++s) states[s].line_smooth = true;
    }
    LineVertex lv[kSetupLanes][2];
    LineInput in[kSetupLanes];
    LineSetup got[kSetupLanes];
    LineSetup* out[kSetupLanes];
    for (int k = 0; k < n; ++k) {
      for (LineVertex& v : lv[k])
        v = {coordinate(rng), coordinate(rng), rng.range(-0.1f, 1.1f), colour(rng), colour(rng), colour(rng),
             colour(rng)};
      // Short lines as a line bundle's, from one end's neighbourhood.
      if (rng.coin(0.5)) {
        lv[k][1].x = lv[k][0].x + rng.range(-3.0f, 3.0f);
        lv[k][1].y = lv[k][0].y + rng.range(-3.0f, 3.0f);
      }
      if (rng.coin(0.05)) lv[k][1] = lv[k][0];
      if (rng.coin(0.02)) lv[k][rng.index(2)].z = rng.coin() ? std::nanf("") : std::numeric_limits<float>::infinity();
      const uint32_t s = uint32_t(rng.index(3));
      in[k] = {lv[k], &states[s], 7 + s};
      std::memset(static_cast<void*>(&got[k]), 0, sizeof got[k]);
      out[k] = &got[k];
    }
    const unsigned kept = tier.lines(in, n, w, h, out);
    kept_in_lanes += expect_lanes_match(kept, n, got, [&](int k, LineSetup& want) {
      return base.line(lv[k][0], lv[k][1], *in[k].st, w, h, in[k].state, want);
    }, what);
  });
  EXPECT_EQ(groups, 60000);
  EXPECT_GT(kept_in_lanes, 60000);  // the lines' geometry and bounds compared, not only the rejections
}

}  // namespace
