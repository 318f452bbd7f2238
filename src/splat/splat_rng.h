// Per-splat random numbers (DESIGN.md, determinism contract 4; thesis 6.5):
// PCG32 (pcg-cpp) seeded from the scene seed and the splat's octree node
// id, with one stream per purpose. A splat's numbers therefore do not change
// with the view, the drawing order or the thread count.
#pragma once

#include <pcg_random.hpp>

#include <cstdint>

namespace refsplat {

enum class RngPurpose : uint32_t { BundleLines = 1, BundleJitter = 2, BundleTable = 3, IconPhase = 4, Noise = 5, Hairs = 6, NoiseTable = 7 };

class SplatRng {
 public:
  SplatRng(uint64_t scene_seed, uint64_t node_id, RngPurpose purpose)
      : g_(mix(scene_seed ^ mix(node_id + 0x9e3779b97f4a7c15ull)), uint64_t(purpose)) {}
  // Uniform in [0, 1): the top 24 bits of one output, so exactly
  // representable in float and the same on every platform.
  float uniform() { return float(g_() >> 8) * (1.0f / 16777216.0f); }
  // Uniform in [-1, 1).
  float symmetric() { return 2.0f * uniform() - 1.0f; }
  // Skips n draws (in O(log n): PCG's jump ahead).
  void discard(uint64_t n) { g_.advance(n); }

 private:
  static uint64_t mix(uint64_t z) {  // SplitMix64's finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  pcg32 g_;
};

}  // namespace refsplat
