#include "io/image_compare.h"

#include <cmath>
#include <stdexcept>

#include "io/plugins/plugin_api_p.h"
#include "volume/colormap.h"

namespace refsplat {

CompareResult compare_images(const ImageF& a, const ImageF& b, double threshold) {
  return detail::image_plugin().compare_images(a, b, threshold);
}

std::vector<uint8_t> heat_map_rgba8(const ImageF& a, const ImageF& b, double scale) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
  const ColorMap cmap = ColorMap::named("cold-to-hot");
  std::vector<uint8_t> rgba(size_t(a.width) * a.height * 4);
  for (size_t p = 0; p < size_t(a.width) * a.height; ++p) {
    double e = 0;
    for (int c = 0; c < 4; ++c) e = std::max(e, std::fabs(double(a.rgba[p * 4 + c]) - b.rgba[p * 4 + c]));
    const glm::vec3 col = e == 0 ? glm::vec3(0) : cmap.at(float(std::min(1.0, 0.2 + 0.8 * e / scale)));
    for (int c = 0; c < 3; ++c) rgba[p * 4 + c] = uint8_t(std::lround(col[c] * 255));
    rgba[p * 4 + 3] = 255;
  }
  return rgba;
}

void write_heat_map(const ImageF& a, const ImageF& b, double scale, const std::string& path) {
  write_rgba8_image(heat_map_rgba8(a, b, scale), a.width, a.height, path, false);
}

}  // namespace refsplat
