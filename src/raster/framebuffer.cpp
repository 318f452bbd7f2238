#include "raster/framebuffer.h"

#include "util/memory_limit.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace refsplat {

namespace {
struct Unorm8Table {
  float v[256];
  constexpr Unorm8Table() : v() {
    for (int i = 0; i < 256; ++i) v[i] = float(i) / 255.0f;
  }
};
constexpr Unorm8Table kTable;
}  // namespace

const float kUnorm8ToFloat[256] = {
#define R(i) kTable.v[i]
#define R4(i) R(i), R(i + 1), R(i + 2), R(i + 3)
#define R16(i) R4(i), R4(i + 4), R4(i + 8), R4(i + 12)
    R16(0), R16(16), R16(32), R16(48), R16(64), R16(80), R16(96), R16(112),
    R16(128), R16(144), R16(160), R16(176), R16(192), R16(208), R16(224), R16(240),
#undef R16
#undef R4
#undef R
};

const char* to_string(ColorFormat f) { return f == ColorFormat::Float32 ? "float32" : "unorm8"; }

Framebuffer::Framebuffer(int width, int height, ColorFormat format) : width_(width), height_(height), format_(format) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw std::invalid_argument("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 1.." + std::to_string(kMaxSize));
  const size_t n = size_t(width) * size_t(height);
  check_memory(double(n) * double(format == ColorFormat::Float32 ? 16 + 4 : 4 + 4),
               "a " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer");
  if (format == ColorFormat::Float32)
    f32_.assign(n * 4, 0.0f);
  else
    u8_.assign(n * 4, 0);
  depth_.assign(n, 1.0f);
}

void Framebuffer::clear_color(const Rgba& c) {
  clear_color_rect(c, 0, 0, width_ - 1, height_ - 1);
  if (format_ == ColorFormat::Float32) set_known_sign_clean(true);  // clamped: no -0, no NaN
}

void Framebuffer::clear_color_rect(const Rgba& c, int x0, int y0, int x1, int y1) {
  const size_t n = size_t(x1 - x0 + 1);
  if (format_ == ColorFormat::Float32) {
    // GL clamps the clear colour to [0, 1].
    float v[4];
    for (int k = 0; k < 4; ++k) v[k] = c[k] > 0.0f ? (c[k] < 1.0f ? c[k] : 1.0f) : 0.0f;
    for (int k = 0; k < 4; ++k)
      for (int y = y0; y <= y1; ++y)
        std::fill_n(f32_.data() + size_t(k) * pixel_count() + size_t(y) * size_t(width_) + size_t(x0), n, v[k]);
  } else {
    uint8_t v[4];
    for (int k = 0; k < 4; ++k) v[k] = float_to_unorm8(c[k]);
    for (int k = 0; k < 4; ++k)
      for (int y = y0; y <= y1; ++y) std::fill_n(plane_u8(k) + size_t(y) * size_t(width_) + size_t(x0), n, v[k]);
  }
}

void Framebuffer::clear_depth(float d) { clear_depth_rect(d, 0, 0, width_ - 1, height_ - 1); }

void Framebuffer::clear_depth_rect(float d, int x0, int y0, int x1, int y1) {
  d = d > 0.0f ? (d < 1.0f ? d : 1.0f) : 0.0f;
  for (int y = y0; y <= y1; ++y)
    std::fill_n(depth_.data() + size_t(y) * size_t(width_) + size_t(x0), size_t(x1 - x0 + 1), d);
}

Rgba Framebuffer::color(int x, int y) const {
  const size_t i = size_t(y) * width_ + x;
  Rgba c;
  for (int k = 0; k < 4; ++k)
    c[k] = format_ == ColorFormat::Float32 ? plane_f32(k)[i] : kUnorm8ToFloat[plane_u8(k)[i]];
  return c;
}

const uint8_t* Framebuffer::color_bytes() const {
  return format_ == ColorFormat::Float32 ? reinterpret_cast<const uint8_t*>(f32_.data()) : u8_.data();
}

size_t Framebuffer::color_byte_count() const { return format_ == ColorFormat::Float32 ? f32_.size() * 4 : u8_.size(); }

}  // namespace refsplat
