// The colour + depth target of the rasterizer.
//
// Rows are stored bottom-up as in GL window coordinates: pixel (x, y) has its
// centre at (x + 1/2, y + 1/2) and row 0 is the bottom of the image. Image
// writers flip to top-down. Colour is planar (one plane per channel R, G, B,
// A, each width * height values) so that span kernels load and store eight
// pixels of one channel at once.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "raster/state.h"
#include "util/bulk_allocator.h"

namespace refsplat {

enum class ColorFormat : uint8_t {
  Float32,  // RGBA float; blending results are not clamped
  Unorm8,   // RGBA 8-bit unorm, emulating a real 8-bit framebuffer
};

const char* to_string(ColorFormat f);

class Framebuffer {
 public:
  static constexpr int kMaxSize = 16384;
  // Throws std::invalid_argument for sizes outside 1..kMaxSize.
  Framebuffer(int width, int height, ColorFormat format = ColorFormat::Float32);

  int width() const { return width_; }
  int height() const { return height_; }
  ColorFormat format() const { return format_; }

  void clear_color(const Rgba& c);
  void clear_depth(float d);
  // The pixels x0..x1 of rows y0..y1 only (a raster thread's cell), inside
  // the framebuffer; leaves known_sign_clean() as it was.
  void clear_color_rect(const Rgba& c, int x0, int y0, int x1, int y1);
  void clear_depth_rect(float d, int x0, int y0, int x1, int y1);

  // Pixel colour as float (an 8-bit value c reads as c / 255).
  Rgba color(int x, int y) const;
  float depth(int x, int y) const { return depth_[size_t(y) * width_ + x]; }

  size_t pixel_count() const { return size_t(width_) * size_t(height_); }
  // Bytes of the colour and depth planes.
  size_t memory_bytes() const { return f32_.size() * sizeof(float) + u8_.size() + depth_.size() * sizeof(float); }
  // Channel plane k (0..3) of a Float32 / Unorm8 framebuffer. The
  // non-const float planes end known_sign_clean().
  float* plane_f32(int k) {
    if (sign_clean_.load(std::memory_order_relaxed)) sign_clean_.store(false, std::memory_order_relaxed);
    return f32_.data() + size_t(k) * pixel_count();
  }
  const float* plane_f32(int k) const { return f32_.data() + size_t(k) * pixel_count(); }
  uint8_t* plane_u8(int k) { return u8_.data() + size_t(k) * pixel_count(); }
  const uint8_t* plane_u8(int k) const { return u8_.data() + size_t(k) * pixel_count(); }
  float* depth_data() { return depth_.data(); }
  const float* depth_data() const { return depth_.data(); }

  // Whether, as far as the framebuffer knows, no float colour value is -0
  // or NaN: true after construction and clear_color(), false after any
  // non-const plane_f32(); rasterize() sets it back when its DrawList could
  // write neither (raster/noop_fragments_p.h). It spares rasterize() a scan
  // of the planes; it is never a claim about values a caller wrote.
  bool known_sign_clean() const { return sign_clean_.load(std::memory_order_relaxed); }
  void set_known_sign_clean(bool clean) { sign_clean_.store(clean, std::memory_order_relaxed); }

  Framebuffer(const Framebuffer& o)
      : width_(o.width_), height_(o.height_), format_(o.format_), f32_(o.f32_), u8_(o.u8_), depth_(o.depth_),
        sign_clean_(o.known_sign_clean()) {}
  Framebuffer(Framebuffer&& o) noexcept
      : width_(o.width_), height_(o.height_), format_(o.format_), f32_(std::move(o.f32_)), u8_(std::move(o.u8_)),
        depth_(std::move(o.depth_)), sign_clean_(o.known_sign_clean()) {}
  Framebuffer& operator=(const Framebuffer& o) {
    if (this != &o) *this = Framebuffer(o);
    return *this;
  }
  Framebuffer& operator=(Framebuffer&& o) noexcept {
    width_ = o.width_, height_ = o.height_, format_ = o.format_;
    f32_ = std::move(o.f32_), u8_ = std::move(o.u8_), depth_ = std::move(o.depth_);
    set_known_sign_clean(o.known_sign_clean());
    return *this;
  }

  // The colour plane's bytes (f32 or u8), for hashing and comparing.
  const uint8_t* color_bytes() const;
  size_t color_byte_count() const;

 private:
  int width_, height_;
  ColorFormat format_;
  // Bulk blocks: huge pages, and reused from frame to frame (first touches
  // of fresh 4 KB pages were 8 % of a 512^2 `refsplat render`).
  std::vector<float, BulkAllocator<float>> f32_;
  std::vector<uint8_t, BulkAllocator<uint8_t>> u8_;
  std::vector<float, BulkAllocator<float>> depth_;
  // Written by the raster's threads (plane_f32()), hence atomic.
  std::atomic<bool> sign_clean_{true};
};

// GL's conversion of a colour component to 8-bit unorm: clamp to [0, 1],
// multiply by 255, round to nearest.
inline uint8_t float_to_unorm8(float v) {
  v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;  // also maps NaN to 0
  return uint8_t(v * 255.0f + 0.5f);
}

// c / 255.0f, correctly rounded, for c in 0..255.
extern const float kUnorm8ToFloat[256];

}  // namespace refsplat
