// PNG encoding through libpng, in memory (private to src/io): the common
// image output, kept out of the image plugin so that a render loads none of
// OpenImageIO's libraries.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace refsplat::detail {

// Top-down RGBA8 pixels as a PNG file's bytes, RGB (alpha dropped) when
// !alpha; 8 bits a channel, tEXt Software = refsplat. Throws
// std::runtime_error naming `name` when libpng fails.
std::vector<uint8_t> encode_png(const uint8_t* rgba, int width, int height, bool alpha, const std::string& name);

}  // namespace refsplat::detail
