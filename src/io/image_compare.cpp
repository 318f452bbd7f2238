#include "io/image_compare.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <stdexcept>

#include "volume/colormap.h"

namespace refsplat {

namespace {

OIIO::ImageBuf to_buf(const ImageF& img) {
  OIIO::ImageBuf b(OIIO::ImageSpec(img.width, img.height, 4, OIIO::TypeDesc::FLOAT));
  b.set_pixels(OIIO::ROI(0, img.width, 0, img.height, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, img.rgba.data());
  return b;
}

}  // namespace

CompareResult compare_images(const ImageF& a, const ImageF& b, double threshold) {
  CompareResult r;
  if (a.width != b.width || a.height != b.height) {
    r.size_mismatch = true;
    return r;
  }
  const OIIO::ImageBuf ba = to_buf(a), bb = to_buf(b);
  const auto cr = OIIO::ImageBufAlgo::compare(ba, bb, float(threshold), float(threshold));
  r.mean_error = cr.meanerror;
  r.rms_error = cr.rms_error;
  r.psnr = cr.PSNR;
  r.max_error = cr.maxerror;
  r.max_x = cr.maxx;
  r.max_y = cr.maxy;
  r.max_channel = cr.maxc;
  r.pixels = size_t(a.width) * size_t(a.height);
  r.pixels_over = size_t(cr.nfail);
  return r;
}

void write_heat_map(const ImageF& a, const ImageF& b, double scale, const std::string& path) {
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
  write_rgba8_image(rgba, a.width, a.height, path, false);
}

}  // namespace refsplat
