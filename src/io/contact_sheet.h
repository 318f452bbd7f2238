// Contact sheets: labelled panels of rendered images in a grid, written
// through OpenImageIO (labels drawn with its text renderer and the DejaVu
// font where available).
#pragma once

#include <string>
#include <vector>

#include "raster/framebuffer.h"

namespace refsplat {

struct Panel {
  std::string label;
  Framebuffer image;
};

// All panels must have the same size. Throws std::runtime_error on failure.
void write_contact_sheet(const std::vector<Panel>& panels, int columns, const std::string& title,
                         const std::string& path);

}  // namespace refsplat
