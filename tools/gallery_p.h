// What the gallery's technique files share (tools/gallery*.cpp).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "io/contact_sheet.h"
#include "scene/scene.h"

namespace refsplat {

// Writes one contact sheet: file name (without .png), title, panels, columns.
using SheetWriter = std::function<void(const std::string&, const std::string&, const std::vector<Panel>&, int)>;

// The scene rendered at a frame, labelled.
Panel render_panel(const std::string& label, const Scene& s, int frame = 0);

// A texture channel (n x n floats) as a grey image of size x size pixels,
// enlarged with nearest-neighbour.
Framebuffer channel_image(const std::vector<float>& v, int n, int size);

// The Noise Splats sheets (figures 8-2 to 8-23).
void noise_gallery(int size, int threads, const SheetWriter& sheet);

// The Hair Splats sheets (figures 7-1 to 7-5 and parameter sweeps).
void hair_gallery(int size, int threads, const SheetWriter& sheet);

}  // namespace refsplat
