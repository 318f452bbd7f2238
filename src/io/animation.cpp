#include "io/animation.h"

#include <cstdio>
#include <cctype>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/plugins/plugin_api_p.h"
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
  std::vector<std::vector<uint8_t>> rgba;
  rgba.reserve(frames.size());
  for (const Framebuffer& f : frames) {
    if (f.width() != w || f.height() != h) throw std::runtime_error("animation frames differ in size");
    rgba.push_back(to_rgba8_top_down(f));
  }
  write_bytes_atomically(path, detail::image_plugin().encode_gif(rgba, w, h, fps, path));
}

}  // namespace refsplat
