// The rasterizer: DrawList -> per-tile bins -> per-tile raster -> Framebuffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "raster/drawlist.h"
#include "raster/framebuffer.h"

namespace refsplat {

// The tiers of raster kernels (DESIGN.md, determinism contract 2). All
// three give the same bits; the reference is the generic code every rule of
// docs/raster.md is written in, the others specialise it per state class.
enum class RasterPath : uint8_t {
  Reference,  // the generic reference path for every primitive
  Scalar,     // the specialised scalar kernels where a state class has one
  Simd,       // the 8-lane SIMD (AVX2) kernels where the class and the CPU have one, else scalar
  Wide,       // the 16-lane SIMD (AVX-512) kernels where the class and the CPU have one, else simd
};
const char* to_string(RasterPath p);
// Throws std::invalid_argument for a name other than reference, scalar, simd, wide.
RasterPath raster_path_from_string(const std::string& name);

// The default tier: wide, unless the environment says otherwise:
// REFSPLAT_RASTER_PATH=reference|scalar|simd|wide, or REFSPLAT_REFERENCE=1 (the
// older spelling of reference). Read once per process.
RasterPath default_raster_path();

// Limits the raster's fixed-size structures are built for.
constexpr int kMaxTileSize = 1024;
constexpr size_t kMaxBatchPrimitives = size_t(1) << 28;

// Who sets up and draws what (docs/performance.md, "The cell schedule"). Both
// give the same bytes and the same RasterStats.
enum class RasterSchedule : uint8_t {
  Auto,   // cells for more than one thread, tiles for one
  Tiles,  // set-ups by chunk, then drawing by tile (heavy ones in strips), a barrier between, per batch
  Cells,  // each thread owns a run of rows and walks the whole DrawList, never waiting
};
const char* to_string(RasterSchedule s);

struct RasterOptions {
  int threads = 0;                    // worker threads; 0 = all hardware threads
  // Square tiles, in pixels (4..kMaxTileSize). 128 drew one-thread frames
  // 3-6 % faster than 64 (fewer primitives drawn in two tiles or more) and
  // two-thread frames as fast, heavy tiles being cut into strips
  // (docs/performance.md, "Tiles of 128 pixels"); the result never depends on it.
  int tile_size = 128;
  // Bins are flushed after this many primitives. Small enough that a batch's
  // set-ups stay in cache: 8192 drew the tornado scenes 1.1-1.4x faster than
  // 65536 (docs/performance.md); the result never depends on it.
  size_t batch_primitives = 8192;
  RasterPath path = default_raster_path();
  RasterSchedule schedule = RasterSchedule::Auto;
  // The tiers other than the reference drop triangles whose fragments
  // provably leave every pixel unchanged: alpha 0 under "over" blending
  // (docs/raster.md, "Triangles that change nothing"). The image is the
  // same bits either way; RasterStats then counts them as dropped, and
  // their fragments not at all.
  bool drop_noop_triangles = true;
  // Called on the calling thread after each batch with the primitives done
  // and the total (for progress reports); may be empty.
  std::function<void(uint64_t done, uint64_t total)> progress;
};

struct RasterStats {
  uint64_t primitives = 0;  // triangles (a quad counts 2), lines and points submitted
  uint64_t culled = 0;      // dropped at setup: off-screen, degenerate or invalid
  uint64_t dropped = 0;     // dropped at setup as changing no pixel (RasterOptions::drop_noop_triangles)
  uint64_t fragments = 0;   // fragments that reached the per-fragment operations
  uint64_t batches = 0;
  RasterSchedule schedule = RasterSchedule::Tiles;  // the one that ran (never Auto)
  uint64_t fast_path_primitives = 0;  // tile jobs (a primitive in one tile) drawn by a scalar or SIMD kernel
  uint64_t paired_quads = 0;          // quads drawn in one pass (TriangleSetup::paired, or a SIMD tier's quad kernel)
};

// Renders dl into fb, whose size must equal the DrawList's. The result is the
// same, byte for byte, for every thread count, tile size and batch size.
// Throws std::invalid_argument on a size mismatch or bad options.
RasterStats rasterize(const DrawList& dl, Framebuffer& fb, const RasterOptions& options = {});

// The tier REFSPLAT_RASTER_PATH / REFSPLAT_REFERENCE ask for, read now
// (default_raster_path() reads it once); wide when they ask for nothing.
// Throws std::invalid_argument for an unknown REFSPLAT_RASTER_PATH.
RasterPath raster_path_from_environment();

}  // namespace refsplat
