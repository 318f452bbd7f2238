// `refsplat animate`: a frame sequence (an orbit, the icons' time dynamics,
// a time series), in one process, as one shard of a scheduler's job array
// (--shard K/N), or spread over the ranks of an MPI job; resumable from its
// manifest (--resume); and the gallery's sheets, shared out the same way.
// docs/clusters.md.
#pragma once

#include "command_line.h"

namespace refsplat::cli {

// Returns the exit code: 0, or 1 after an error, which every rank of an
// MPI job reports as one message (printed by rank 0).
int run_animate_command(CommandLine& cl);

// `refsplat gallery`, whose sheets are shared out the same way.
int run_gallery_command(const CommandLine& cl);

}  // namespace refsplat::cli
