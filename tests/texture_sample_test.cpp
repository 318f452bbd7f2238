// LINEAR and NEAREST sampling (GL 1.5 3.8.8) at texel centres and edges with
// REPEAT, CLAMP (border colour) and CLAMP_TO_EDGE, against hand values.
#include <gtest/gtest.h>

#include <cmath>

#include "raster/texture.h"

using namespace refsplat;

namespace {

// A 4x2 LUMINANCE texture: row 0 = 0, 0.25, 0.5, 1; row 1 = 1, 1, 1, 1.
Texture ramp() { return Texture::from_f32(TexFormat::Luminance, 4, 2, {0, 0.25f, 0.5f, 1, 1, 1, 1, 1}); }

float L(const Texture& t, TexFilter f, TexWrap ws, TexWrap wt, float s, float tt, Rgba border = {0, 0, 0, 0}) {
  return sample_texture(t, SamplerState{f, ws, wt, border}, s, tt).v[0];
}

TEST(TextureSample, LinearAtTexelCentresReturnsTheTexel) {
  const Texture t = ramp();
  const float row0[4] = {0, 0.25f, 0.5f, 1};
  for (int i = 0; i < 4; ++i) {
    const float s = (i + 0.5f) / 4;
    for (TexWrap w : {TexWrap::Repeat, TexWrap::Clamp, TexWrap::ClampToEdge})
      EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, w, w, s, 0.25f), row0[i]) << to_string(w) << " i=" << i;
  }
}

TEST(TextureSample, LinearBetweenCentresInterpolates) {
  const Texture t = ramp();
  // s = 0.25: u = 1, u - 1/2 = 0.5 -> halfway between texels 0 and 1.
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::Repeat, TexWrap::ClampToEdge, 0.25f, 0.25f), 0.125f);
  // s = 0.625: u = 2.5 -> texel 2 exactly; s = 0.6875: u = 2.75 -> 0.5 + 0.25 * 0.5.
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::Repeat, TexWrap::ClampToEdge, 0.6875f, 0.25f), 0.625f);
  // Between the rows at t = 0.5 (v = 1): average of the two rows.
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::Repeat, TexWrap::ClampToEdge, 0.375f, 0.5f), 0.625f);
}

TEST(TextureSample, EdgesUnderEachWrapMode) {
  const Texture t = ramp();
  // s = 0: u - 1/2 = -0.5: REPEAT mixes texel 3 and texel 0 equally.
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::Repeat, TexWrap::ClampToEdge, 0.0f, 0.25f), 0.5f);
  // CLAMP mixes the border (0.8 here) with texel 0.
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::Clamp, TexWrap::ClampToEdge, 0.0f, 0.25f, {0.8f, 0, 0, 1}), 0.4f);
  // CLAMP_TO_EDGE clamps s to 1/8: exactly texel 0.
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::ClampToEdge, TexWrap::ClampToEdge, 0.0f, 0.25f), 0.0f);
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::ClampToEdge, TexWrap::ClampToEdge, -3.0f, 0.25f), 0.0f);
  // s = 1 under CLAMP_TO_EDGE: texel 3; under CLAMP: half texel 3, half border.
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::ClampToEdge, TexWrap::ClampToEdge, 1.0f, 0.25f), 1.0f);
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::Clamp, TexWrap::ClampToEdge, 1.0f, 0.25f, {0.2f, 0, 0, 1}), 0.6f);
  // REPEAT ignores the integer part: s = 2.5 and -1.5 sample like s = 0.5.
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::Repeat, TexWrap::ClampToEdge, 2.5f, 0.25f), 0.375f);
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::Repeat, TexWrap::ClampToEdge, -1.5f, 0.25f), 0.375f);
  // t under CLAMP at the top edge: row 1 (1.0) half with the border (0).
  EXPECT_FLOAT_EQ(L(t, TexFilter::Linear, TexWrap::ClampToEdge, TexWrap::Clamp, 0.125f, 1.0f), 0.5f);
}

TEST(TextureSample, NearestPicksTheTexelContainingTheCoordinate) {
  const Texture t = ramp();
  EXPECT_FLOAT_EQ(L(t, TexFilter::Nearest, TexWrap::Repeat, TexWrap::Repeat, 0.49f, 0.1f), 0.25f);
  EXPECT_FLOAT_EQ(L(t, TexFilter::Nearest, TexWrap::Repeat, TexWrap::Repeat, 0.5f, 0.1f), 0.5f);
  EXPECT_FLOAT_EQ(L(t, TexFilter::Nearest, TexWrap::Repeat, TexWrap::Repeat, 1.1f, 0.1f), 0.0f);
  EXPECT_FLOAT_EQ(L(t, TexFilter::Nearest, TexWrap::Clamp, TexWrap::Clamp, 1.0f, 0.1f), 1.0f);
  EXPECT_FLOAT_EQ(L(t, TexFilter::Nearest, TexWrap::ClampToEdge, TexWrap::Clamp, -5.0f, 0.1f), 0.0f);
  EXPECT_FLOAT_EQ(L(t, TexFilter::Nearest, TexWrap::Repeat, TexWrap::Clamp, 0.9f, 0.9f), 1.0f);
}

TEST(TextureSample, LuminanceAlphaBorderUsesRedAndAlpha) {
  const Texture t = Texture::from_u8(TexFormat::LuminanceAlpha, 2, 2, {255, 255, 255, 255, 255, 255, 255, 255});
  const TexelValue v =
      sample_texture(t, SamplerState{TexFilter::Linear, TexWrap::Clamp, TexWrap::Clamp, {0.0f, 1, 1, 0.5f}}, 0.0f, 0.0f);
  // s = t = 0: weights 1/4 on the texel (1, 1) and 3/4 on the border (0, 0.5).
  EXPECT_FLOAT_EQ(v.v[0], 0.25f);
  EXPECT_FLOAT_EQ(v.v[1], 0.625f);
}

TEST(TextureSample, EightBitTexelsReadAsCOver255) {
  const Texture t = Texture::from_u8(TexFormat::Luminance, 1, 1, {51});
  EXPECT_EQ(L(t, TexFilter::Nearest, TexWrap::Repeat, TexWrap::Repeat, 0.5f, 0.5f), 51.0f / 255.0f);
}

TEST(TextureSample, BadTexturesAreRejected) {
  EXPECT_THROW(Texture::from_u8(TexFormat::Luminance, 0, 4, {}), std::invalid_argument);
  EXPECT_THROW(Texture::from_u8(TexFormat::Rgba, 2, 2, std::vector<uint8_t>(15)), std::invalid_argument);
  EXPECT_THROW(Texture::from_f32(TexFormat::Luminance, 1, 1, {1.5f}), std::invalid_argument);
  EXPECT_THROW(Texture::from_f32(TexFormat::Luminance, 1, 1, {std::nanf("")}), std::invalid_argument);
}

TEST(TextureSample, NonFiniteCoordinatesSampleAsZero) {
  const Texture t = ramp();
  const float a = L(t, TexFilter::Linear, TexWrap::Repeat, TexWrap::Repeat, std::nanf(""), 0.25f);
  const float b = L(t, TexFilter::Linear, TexWrap::Repeat, TexWrap::Repeat, 0.0f, 0.25f);
  EXPECT_EQ(a, b);
}

}  // namespace
