// `refsplat suite export|run|check` (docs/conformance.md).
#pragma once

#include "command_line.h"

namespace refsplat::cli {

// Runs the suite command; returns the exit code (export: 0; run and check:
// 0 pass, 1 warn, 2 fail). Throws std::runtime_error for a damaged suite or
// a failed write (the caller exits 4 for run and check, 1 for export).
int run_suite_command(const CommandLine& cl);

}  // namespace refsplat::cli
