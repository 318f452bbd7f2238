// The built-in example scenes, which need no data: "tornado" (texture splats
// of the velocity magnitude over an opaque floor), "tornado-line-bundles"
// (colour-coded Line Bundles, thesis chapter 5) and "tornado-vands" (VandS
// Textured Splats, icons coloured by height as in figure 6-6).
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace refsplat {

// Throws std::invalid_argument for an unknown name.
Scene example_scene(const std::string& name);
std::vector<std::string> example_names();

}  // namespace refsplat
