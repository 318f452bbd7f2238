#include "io/image_hash.h"

#include <cstdio>

namespace refsplat {

uint64_t hash_bytes(const uint8_t* data, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

uint64_t hash_framebuffer(const Framebuffer& fb) {
  const uint64_t c = hash_bytes(fb.color_bytes(), fb.color_byte_count());
  const uint64_t d = hash_bytes(reinterpret_cast<const uint8_t*>(fb.depth_data()),
                                size_t(fb.width()) * fb.height() * sizeof(float));
  return c ^ (d * 0x9e3779b97f4a7c15ull);
}

std::string hex64(uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace refsplat
