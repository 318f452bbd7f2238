// `refsplat render --bricks K`, in one process or over mpirun's ranks
// (docs/clusters.md).
#pragma once

#include "command_line.h"

namespace refsplat::cli {

// Whether render is to draw in bricks: --bricks, or a job of several ranks.
bool render_is_bricked(const CommandLine& cl);

// Returns the exit code; an error on any rank is reported once, by rank 0.
int run_bricked_render(const CommandLine& cl);

}  // namespace refsplat::cli
