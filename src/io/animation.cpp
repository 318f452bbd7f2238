#include "io/animation.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cctype>
#include <stdexcept>

#include "io/encoded_image_p.h"
#include "io/image_io.h"

namespace refsplat {

std::string frame_path(const std::string& pattern, int frame) {
  size_t conversions = 0;
  for (size_t i = 0; i + 1 < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    if (j >= pattern.size() || pattern[j] != 'd')
      throw std::invalid_argument("frame pattern '" + pattern + "' may only hold %d conversions (such as %04d)");
    ++conversions;
    i = j;
  }
  if (conversions != 1) throw std::invalid_argument("frame pattern '" + pattern + "' needs exactly one %d (such as out_%04d.png)");
  char buf[4096];
  std::snprintf(buf, sizeof buf, pattern.c_str(), frame);
  return buf;
}

void write_gif(const std::vector<Framebuffer>& frames, double fps, const std::string& path) {
  if (frames.empty()) throw std::invalid_argument("an animation needs frames");
  const int w = frames[0].width(), h = frames[0].height();
  detail::write_encoded_image(path, [&](OIIO::ImageOutput& out) {
    if (!out.supports("multiimage")) throw std::runtime_error("cannot write " + path + ": no animated GIF support");
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("FramesPerSecond", OIIO::TypeRational, std::vector<int>{int(fps * 1000), 1000}.data());
    spec.attribute("oiio:LoopCount", 0);
    std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
    if (!out.open(path, int(specs.size()), specs.data())) throw std::runtime_error("cannot write " + path + ": " + out.geterror());
    for (size_t f = 0; f < frames.size(); ++f) {
      if (frames[f].width() != w || frames[f].height() != h) throw std::runtime_error("animation frames differ in size");
      if (f > 0 && !out.open(path, spec, OIIO::ImageOutput::AppendSubimage))
        throw std::runtime_error("cannot write " + path + ": " + out.geterror());
      const std::vector<uint8_t> rgba = to_rgba8_top_down(frames[f]);
      const OIIO::stride_t px = 4;
      if (!out.write_image(OIIO::TypeDesc::UINT8, rgba.data(), px, px * w))
        throw std::runtime_error("cannot write " + path + ": " + out.geterror());
    }
    if (!out.close()) throw std::runtime_error("cannot write " + path + ": " + out.geterror());
  });
}

}  // namespace refsplat
