// Which primitives could have drawn a pixel: those whose window-space
// bounds hold it. `refsplat diff --drawlist` and the suite's report name
// them at the worst pixel, so a failure points at the DrawList's commands.
#pragma once

#include <string>
#include <vector>

#include "raster/drawlist.h"

namespace refsplat::conformance {

// The first `most` primitives of dl whose bounds (lines and points widened
// by half their width plus a pixel) hold pixel (x, y), counted bottom-up as
// the DrawList's rows: "quad #12 (command 5, state 3)".
std::vector<std::string> primitives_covering(const DrawList& dl, int x, int y, size_t most);

}  // namespace refsplat::conformance
