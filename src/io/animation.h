// Animations: numbered frame files from a printf-style pattern, and an
// animated GIF through OpenImageIO.
#pragma once

#include <string>
#include <vector>

#include "raster/framebuffer.h"

namespace refsplat {

// The file name of a frame: `pattern` must hold exactly one integer
// conversion such as %d or %04d. Throws std::invalid_argument otherwise.
std::string frame_path(const std::string& pattern, int frame);

// Writes the frames as one looping animated GIF (8-bit, RGB). All frames must
// have the same size.
void write_gif(const std::vector<Framebuffer>& frames, double fps, const std::string& path);

}  // namespace refsplat
