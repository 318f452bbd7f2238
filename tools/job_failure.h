// How the ranks of a job end after a failure they have agreed on
// (cluster/comm.h's first_error): rank 0 prints the one message and exits
// 1; the others exit 0, so that mpirun does not kill rank 0 before it has
// said why (the job's status is rank 0's), and silently, since mpirun may
// kill them as they exit.
#pragma once

#include <cstdio>
#include <string>

#include "io/atomic_file.h"

namespace refsplat::cli {

inline int report_job_failure(const std::string& error, bool lead) {
  if (!lead) {
    end_quietly_on_interrupt();
    return 0;
  }
  std::fprintf(stderr, "refsplat: error: %s\n", error.c_str());
  return 1;
}

}  // namespace refsplat::cli
