// Textures: LUMINANCE, LUMINANCE_ALPHA and RGBA images with 8-bit unorm or
// float32 texels, and GL 1.5 sampling (sections 3.8.7-3.8.8).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "raster/state.h"

namespace refsplat {

namespace detail {
class TapCache;
}

enum class TexFormat : uint8_t { Luminance, LuminanceAlpha, Rgba };
enum class TexelType : uint8_t { U8, F32 };

constexpr int channel_count(TexFormat f) { return f == TexFormat::Luminance ? 1 : f == TexFormat::LuminanceAlpha ? 2 : 4; }
const char* to_string(TexFormat f);

// An immutable texture image. The texels as uploaded are kept (for the
// DrawList file); sampling reads a float copy made once at upload so that
// 8-bit and float textures share one filtering code path (u8 c becomes
// c / 255.0f, correctly rounded).
class Texture {
 public:
  Texture() = default;
  // Throws std::invalid_argument on bad sizes or data length.
  static Texture from_u8(TexFormat format, int width, int height, std::vector<uint8_t> texels);
  static Texture from_f32(TexFormat format, int width, int height, std::vector<float> texels);

  TexFormat format() const { return format_; }
  TexelType type() const { return type_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channel_count(format_); }
  const std::vector<uint8_t>& u8_texels() const { return u8_; }
  const std::vector<float>& f32_texels() const { return f32_; }
  // Texel (i, j) channel c as float; i, j must be in range.
  float texel(int i, int j, int c) const { return values_[(size_t(j) * width_ + i) * channels() + c]; }
  const float* values() const { return values_.data(); }
  // Whether a texel is -0 (float textures take [-0, 1]; 8-bit ones never
  // hold -0). The raster skips fragments that change nothing only when no
  // state can write a -0 (noop_fragments_p.h).
  bool has_negative_zero() const { return negative_zero_; }
  // Tables derived from the texels for the fast paths (texture_taps_p.h),
  // built on first use and shared by every copy of the texture and every
  // DrawList it is uploaded to. Null for a default-constructed texture.
  detail::TapCache* tap_cache() const { return taps_.get(); }

  bool operator==(const Texture& o) const {
    return format_ == o.format_ && type_ == o.type_ && width_ == o.width_ && height_ == o.height_ && u8_ == o.u8_ &&
           f32_ == o.f32_;
  }

 private:
  TexFormat format_ = TexFormat::Luminance;
  TexelType type_ = TexelType::U8;
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> u8_;
  std::vector<float> f32_;
  std::vector<float> values_;
  bool negative_zero_ = false;
  std::shared_ptr<detail::TapCache> taps_;
};

constexpr int kMaxTextureSize = 8192;

// What a sampler needs from the pipeline state.
struct SamplerState {
  TexFilter filter = TexFilter::Linear;
  TexWrap wrap_s = TexWrap::Repeat;
  TexWrap wrap_t = TexWrap::Repeat;
  Rgba border{0, 0, 0, 0};
};

// A filtered texture value. Channels the format lacks are left undefined;
// the texture environment reads only the ones the format has
// (L: v[0]; LA: v[0], v[1]; RGBA: v[0..3]).
struct TexelValue {
  float v[4];
};

// GL 1.5 3.8.8 sampling at (s, t) with one filter (the caller chooses the
// minification or magnification filter).
TexelValue sample_texture(const Texture& tex, const SamplerState& sampler, float s, float t);

}  // namespace refsplat
