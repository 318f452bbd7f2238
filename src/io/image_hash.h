// Hashes of rendered images, for golden tests and for `refsplat render`'s
// report: 64-bit FNV-1a over the colour plane's bytes, printed as 16 hex
// digits. Stable across platforms with the same float representation.
#pragma once

#include <cstdint>
#include <string>

#include "raster/framebuffer.h"

namespace refsplat {

uint64_t hash_bytes(const uint8_t* data, size_t n);
uint64_t hash_framebuffer(const Framebuffer& fb);  // colour plane and depth plane
std::string hex64(uint64_t h);

}  // namespace refsplat
