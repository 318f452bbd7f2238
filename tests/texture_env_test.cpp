// The texture environment rows of GL 1.5 tables 3.22/3.23 against values
// computed by hand, both on the function itself and end to end through a
// rendered quad.
#include <gtest/gtest.h>

#include "raster/fragment_p.h"
#include "test_util.h"

using namespace refsplat;

namespace {

constexpr float kCf[4] = {0.8f, 0.4f, 0.2f, 0.6f};  // fragment colour
const Rgba kCc{0.1f, 0.9f, 0.5f, 0.3f};             // env colour

struct EnvCase {
  TexFormat format;
  TexEnvMode mode;
  TexelValue texel;
  float expect[4];
};

// Expected values written out by hand from the tables, not by the formula
// code: e.g. BLEND on L with Lt = 0.25: Cv = Cf * 0.75 + Cc * 0.25.
const EnvCase kCases[] = {
    // LUMINANCE, Lt = 0.25
    {TexFormat::Luminance, TexEnvMode::Replace, {{0.25f}}, {0.25f, 0.25f, 0.25f, 0.6f}},
    {TexFormat::Luminance, TexEnvMode::Modulate, {{0.25f}}, {0.2f, 0.1f, 0.05f, 0.6f}},
    {TexFormat::Luminance, TexEnvMode::Blend, {{0.25f}}, {0.625f, 0.525f, 0.275f, 0.6f}},
    {TexFormat::Luminance, TexEnvMode::Decal, {{0.25f}}, {0.8f, 0.4f, 0.2f, 0.6f}},
    // LUMINANCE_ALPHA, Lt = 0.25, At = 0.5
    {TexFormat::LuminanceAlpha, TexEnvMode::Replace, {{0.25f, 0.5f}}, {0.25f, 0.25f, 0.25f, 0.5f}},
    {TexFormat::LuminanceAlpha, TexEnvMode::Modulate, {{0.25f, 0.5f}}, {0.2f, 0.1f, 0.05f, 0.3f}},
    {TexFormat::LuminanceAlpha, TexEnvMode::Blend, {{0.25f, 0.5f}}, {0.625f, 0.525f, 0.275f, 0.3f}},
    {TexFormat::LuminanceAlpha, TexEnvMode::Decal, {{0.25f, 0.5f}}, {0.8f, 0.4f, 0.2f, 0.6f}},
    // RGBA, Ct = (0.5, 0.25, 1, 0.75)
    {TexFormat::Rgba, TexEnvMode::Replace, {{0.5f, 0.25f, 1.0f, 0.75f}}, {0.5f, 0.25f, 1.0f, 0.75f}},
    {TexFormat::Rgba, TexEnvMode::Modulate, {{0.5f, 0.25f, 1.0f, 0.75f}}, {0.4f, 0.1f, 0.2f, 0.45f}},
    // BLEND: Cf (1 - Ct) + Cc Ct = (0.4 + 0.05, 0.3 + 0.225, 0 + 0.5), A = 0.45
    {TexFormat::Rgba, TexEnvMode::Blend, {{0.5f, 0.25f, 1.0f, 0.75f}}, {0.45f, 0.525f, 0.5f, 0.45f}},
    // DECAL: Cf (1 - At) + Ct At = (0.2 + 0.375, 0.1 + 0.1875, 0.05 + 0.75), A = Af
    {TexFormat::Rgba, TexEnvMode::Decal, {{0.5f, 0.25f, 1.0f, 0.75f}}, {0.575f, 0.2875f, 0.8f, 0.6f}},
};

TEST(TextureEnv, TableRowsMatchHandComputedValues) {
  for (const EnvCase& c : kCases) {
    float out[4] = {kCf[0], kCf[1], kCf[2], kCf[3]};
    detail::texture_env(c.mode, c.format, kCc, c.texel, out);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(out[k], c.expect[k], 1e-6f) << to_string(c.format) << " " << to_string(c.mode) << " channel " << k;
  }
}

// The same rows end to end: a 1x1 texture, NEAREST, on an opaque quad with
// the fragment colour kCf, into a float framebuffer without blending.
TEST(TextureEnv, RenderedQuadMatchesTable) {
  for (const EnvCase& c : kCases) {
    DrawList dl(4, 4);
    const int nc = channel_count(c.format);
    const uint32_t id = dl.upload_texture(
        Texture::from_f32(c.format, 1, 1, std::vector<float>(c.texel.v, c.texel.v + nc)));
    PipelineState st;
    st.texture_enable = true;
    st.texture = id;
    st.env_mode = c.mode;
    st.env_color = kCc;
    st.min_filter = st.mag_filter = TexFilter::Nearest;
    dl.set_state(st);
    auto v = [&](float x, float y) { return Vertex{x, y, 0.5f, 1, kCf[0], kCf[1], kCf[2], kCf[3], 0.5f, 0.5f}; };
    dl.quad(v(0, 0), v(4, 0), v(4, 4), v(0, 4));
    const Framebuffer fb = test::render(dl);
    const Rgba px = fb.color(2, 1);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(px[k], c.expect[k], 1e-6f) << to_string(c.format) << " " << to_string(c.mode) << " channel " << k;
  }
}

// The thesis's vector-icon colouring (6.6) is the BLEND row: I = Cp (1 - It)
// + Ct It, alpha = alpha_t alpha_p, with the icon colour as env colour.
TEST(TextureEnv, BlendIsTheThesisIconEquation) {
  const float cp[4] = {0.2f, 0.3f, 0.4f, 0.5f};
  const Rgba ct{1.0f, 0.0f, 0.5f, 1.0f};
  for (float it : {0.0f, 0.3f, 1.0f}) {
    for (float at : {0.0f, 0.7f, 1.0f}) {
      float out[4] = {cp[0], cp[1], cp[2], cp[3]};
      detail::texture_env(TexEnvMode::Blend, TexFormat::LuminanceAlpha, ct, TexelValue{{it, at}}, out);
      for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(out[k], cp[k] * (1 - it) + ct[k] * it);
      EXPECT_FLOAT_EQ(out[3], at * cp[3]);
    }
  }
}

}  // namespace
