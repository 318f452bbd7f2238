#include "splat/footprint_texture.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace refsplat {

Texture footprint_texture(const Kernel& k, const FootprintTextureParams& spec, bool opaque_luminance) {
  if (spec.resolution < 2 || spec.resolution > 4096) throw std::invalid_argument("footprint texture size must be in 2..4096");
  if (!(spec.extent > 0.1 && spec.extent < 10)) throw std::invalid_argument("footprint extent must be in (0.1, 10) grid units");
  const int n = spec.resolution;
  const double peak = k.footprint(0);
  std::vector<float> v(size_t(n) * n * 2);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = ((i + 0.5) / n * 2 - 1) * spec.extent, y = ((j + 0.5) / n * 2 - 1) * spec.extent;
      const double f = k.footprint(std::sqrt(x * x + y * y)) / peak;
      v[(size_t(j) * n + i) * 2] = opaque_luminance ? 1.0f : float(f);
      v[(size_t(j) * n + i) * 2 + 1] = float(f);
    }
  if (spec.type == TexelType::F32) return Texture::from_f32(TexFormat::LuminanceAlpha, n, n, std::move(v));
  std::vector<uint8_t> b(v.size());
  for (size_t i = 0; i < v.size(); ++i) b[i] = uint8_t(std::lround(v[i] * 255.0));
  return Texture::from_u8(TexFormat::LuminanceAlpha, n, n, std::move(b));
}

}  // namespace refsplat
