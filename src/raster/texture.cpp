#include "raster/texture.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "raster/texture_sample_p.h"
#include "raster/texture_taps_p.h"

namespace refsplat {

const char* to_string(TexFormat f) {
  switch (f) {
    case TexFormat::Luminance:
      return "LUMINANCE";
    case TexFormat::LuminanceAlpha:
      return "LUMINANCE_ALPHA";
    case TexFormat::Rgba:
      return "RGBA";
  }
  return "?";
}

static void check_size(TexFormat format, int width, int height, size_t count) {
  if (width < 1 || height < 1 || width > kMaxTextureSize || height > kMaxTextureSize)
    throw std::invalid_argument("texture size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 1.." + std::to_string(kMaxTextureSize));
  const size_t want = size_t(width) * size_t(height) * size_t(channel_count(format));
  if (count != want)
    throw std::invalid_argument("texture data has " + std::to_string(count) + " values, " + std::string(to_string(format)) +
                                " " + std::to_string(width) + "x" + std::to_string(height) + " needs " +
                                std::to_string(want));
}

Texture Texture::from_u8(TexFormat format, int width, int height, std::vector<uint8_t> texels) {
  check_size(format, width, height, texels.size());
  Texture t;
  t.format_ = format;
  t.type_ = TexelType::U8;
  t.width_ = width;
  t.height_ = height;
  t.values_.resize(texels.size());
  for (size_t i = 0; i < texels.size(); ++i) t.values_[i] = float(texels[i]) / 255.0f;
  t.u8_ = std::move(texels);
  t.taps_ = std::make_shared<detail::TapCache>();
  return t;
}

Texture Texture::from_f32(TexFormat format, int width, int height, std::vector<float> texels) {
  check_size(format, width, height, texels.size());
  bool negative_zero = false;
  for (float v : texels) {
    if (!(v >= 0.0f && v <= 1.0f)) throw std::invalid_argument("float texels must lie in [0, 1]");
    negative_zero = negative_zero || std::signbit(v);
  }
  Texture t;
  t.negative_zero_ = negative_zero;
  t.format_ = format;
  t.type_ = TexelType::F32;
  t.width_ = width;
  t.height_ = height;
  t.values_ = texels;
  t.f32_ = std::move(texels);
  t.taps_ = std::make_shared<detail::TapCache>();
  return t;
}

TexelValue sample_texture(const Texture& tex, const SamplerState& sampler, float s, float t) {
  return detail::sample(tex, sampler, s, t);
}

}  // namespace refsplat
