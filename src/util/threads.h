// One rule for "how many threads": a positive request is taken as it is,
// 0 means every CPU this process may run on (its affinity mask, as TBB
// reads it: a rank that mpirun binds to one core gets one, not the
// machine's count, which TBB would refuse with a warning).
#pragma once

#include <tbb/info.h>

#include <algorithm>

namespace refsplat {

inline int resolve_threads(int requested) {
  return requested > 0 ? requested : std::max(1, tbb::info::default_concurrency());
}

}  // namespace refsplat
