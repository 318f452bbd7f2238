// The rasterizer: DrawList -> per-tile bins -> per-tile raster -> Framebuffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "raster/drawlist.h"
#include "raster/framebuffer.h"

namespace refsplat {

struct RasterOptions {
  int threads = 0;                    // worker threads; 0 = all hardware threads
  int tile_size = 64;                 // square tiles, in pixels (4..1024)
  // Bins are flushed after this many primitives. Small enough that a batch's
  // set-ups stay in cache: 8192 drew the tornado scenes 1.1-1.4x faster than
  // 65536 (docs/performance.md); the result never depends on it.
  size_t batch_primitives = 8192;
  // Forces the generic reference path for every primitive. The environment
  // variable REFSPLAT_REFERENCE=1 forces it too.
  bool reference = false;
  // Called on the calling thread after each batch with the primitives done
  // and the total (for progress reports); may be empty.
  std::function<void(uint64_t done, uint64_t total)> progress;
};

struct RasterStats {
  uint64_t primitives = 0;  // triangles (a quad counts 2), lines and points submitted
  uint64_t culled = 0;      // dropped at setup: off-screen, degenerate or invalid
  uint64_t fragments = 0;   // fragments that reached the per-fragment operations
  uint64_t batches = 0;
  uint64_t fast_path_primitives = 0;  // triangle tile jobs drawn by a specialised routine
  uint64_t paired_quads = 0;          // quads drawn as one primitive (see TriangleSetup::paired)
};

// Renders dl into fb, whose size must equal the DrawList's. The result is the
// same, byte for byte, for every thread count, tile size and batch size.
// Throws std::invalid_argument on a size mismatch or bad options.
RasterStats rasterize(const DrawList& dl, Framebuffer& fb, const RasterOptions& options = {});

// True when REFSPLAT_REFERENCE is set to a non-empty value other than "0".
bool reference_forced_by_environment();

}  // namespace refsplat
