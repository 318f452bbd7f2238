// PNG decoding through libpng (private to src/io): diff's most common input,
// read here rather than through OpenImageIO so that libpng's limits can be
// set. OpenImageIO 2.4 leaves libpng's chunk size unlimited: a 355-byte file
// whose text chunk claims 1.7 GB made `refsplat diff` use 1.8 GB and take
// 19 s (found by the image fuzzer); here a chunk may not exceed 8 MiB.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace refsplat::detail {

struct DecodedPng {
  int width = 0, height = 0, channels = 0;  // channels: 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA
  std::vector<float> values;                 // top-down rows, channels per pixel, 0..1 (c / 255 or c / 65535)
};

// Throws std::runtime_error "cannot read NAME: ..." for anything libpng
// refuses, a size over 65536 a side, or a decode over the memory limit.
DecodedPng decode_png(const uint8_t* data, size_t size, const std::string& name);

}  // namespace refsplat::detail
