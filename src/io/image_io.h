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

// Top-down RGBA8 pixels as PNG bytes (RGB when !alpha), for pages that
// carry their images inline.
std::vector<uint8_t> encode_png_rgba8(const std::vector<uint8_t>& rgba, int width, int height, bool alpha = true);

// Reads any image OpenImageIO can read as top-down float RGBA (missing
// channels: colour from the first channel, alpha 1).
struct ImageF {
  int width = 0, height = 0;
  std::vector<float> rgba;
  int file_channels = 4;  // the file's own: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (alpha 1 where it had none)
};
ImageF read_image(const std::string& path);

}  // namespace refsplat
