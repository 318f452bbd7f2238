// One rule for "how many threads": a positive request is taken as it is,
// 0 means every hardware thread (at least one where the count is unknown).
#pragma once

#include <algorithm>
#include <thread>

namespace refsplat {

inline int resolve_threads(int requested) {
  return requested > 0 ? requested : int(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace refsplat
