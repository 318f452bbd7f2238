// What the commands that draw a scene share (render, animate, info).
#pragma once

#include <cstdint>
#include <string>

#include "command_line.h"
#include "scene/scene.h"
#include "volume/field.h"

namespace refsplat::cli {

Scene load_scene(const SceneSource& src);

// The scene's volume, with what its reader noticed shown as warnings.
Volume scene_volume_warned(const Scene& scene);

// Most primitives outside the image is a camera that misses the volume
// (an eye inside a stretched volume, a far target): say so.
void warn_if_culled(uint64_t culled, uint64_t primitives);

// ", N skipped as changing no pixel" for the summary line (RasterStats::dropped), or "".
std::string dropped_note(uint64_t dropped);

}  // namespace refsplat::cli
