// SplitMix64 (Steele, Lea and Flood, 2014): a tiny generator with a fixed
// specification, for inputs that must be the same on every platform (the
// std:: distributions are implementation-defined): the conformance suite's
// cases and the tests' random inputs. Not for the techniques' per-splat
// numbers, which are seeded by octree node (splat/splat_rng.h).
#pragma once

#include <cstdint>

namespace refsplat {

struct SplitMix64 {
  uint64_t s;
  uint64_t next_u64() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next_u64() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1), 53 bits
};

}  // namespace refsplat
