// Image output through OpenImageIO. The format follows the extension:
// .png (8-bit RGBA), .exr (float RGBA), .tif/.tiff (8-bit, or float for a
// float framebuffer). Written to a temporary file and renamed, so a failed
// write never leaves a partial image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "raster/framebuffer.h"

namespace refsplat {

// Top-down RGBA8 pixels of the framebuffer (GL's conversion for floats).
std::vector<uint8_t> to_rgba8_top_down(const Framebuffer& fb);

// Throws std::runtime_error with the reason on failure. Without `alpha` the
// file holds RGB only: a framebuffer's alpha is whatever the blend functions
// left in it (GL semantics), which image viewers would composite against
// their own background.
void write_image(const Framebuffer& fb, const std::string& path, bool alpha = false);

// Writes top-down RGBA8 pixels (for contact sheets and diff images).
void write_rgba8_image(const std::vector<uint8_t>& rgba, int width, int height, const std::string& path,
                       bool alpha = true);

// Reads any image OpenImageIO can read as top-down float RGBA (missing
// channels: colour from the first channel, alpha 1).
struct ImageF {
  int width = 0, height = 0;
  std::vector<float> rgba;
};
ImageF read_image(const std::string& path);

}  // namespace refsplat
