// rasterize(): the checks of its arguments, the call's read-only context
// (Frame: each state's kernels, the no-op drops), and the choice of the
// schedule that sets up and draws the primitives (schedule_tiles.cpp,
// schedule_cells.cpp). Every schedule draws each pixel's primitives in
// submission order, so the result does not depend on it, nor on the thread
// count, tile size or batch size.
#include "raster/renderer.h"

#include <tbb/task_arena.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "raster/schedule_p.h"
#include "util/fp_env.h"
#include "util/threads.h"

namespace refsplat {

const char* to_string(RasterPath p) {
  switch (p) {
    case RasterPath::Reference:
      return "reference";
    case RasterPath::Scalar:
      return "scalar";
    case RasterPath::Simd:
      return "simd";
    case RasterPath::Wide:
      return "wide";
  }
  return "?";
}

const char* to_string(RasterSchedule s) {
  switch (s) {
    case RasterSchedule::Auto:
      return "auto";
    case RasterSchedule::Tiles:
      return "tiles";
    case RasterSchedule::Cells:
      return "cells";
  }
  return "?";
}

RasterPath raster_path_from_string(const std::string& name) {
  if (name == "reference") return RasterPath::Reference;
  if (name == "scalar") return RasterPath::Scalar;
  if (name == "simd") return RasterPath::Simd;
  if (name == "wide") return RasterPath::Wide;
  throw std::invalid_argument("unknown raster path '" + name + "' (known: reference, scalar, simd, wide)");
}

RasterPath raster_path_from_environment() {
  if (const char* v = std::getenv("REFSPLAT_RASTER_PATH"); v != nullptr && v[0] != '\0')
    return raster_path_from_string(v);
  const char* r = std::getenv("REFSPLAT_REFERENCE");
  if (r != nullptr && r[0] != '\0' && std::string(r) != "0") return RasterPath::Reference;
  return RasterPath::Wide;
}

RasterPath default_raster_path() {
  static const RasterPath path = raster_path_from_environment();
  return path;
}

namespace detail {

Frame::Frame(const DrawList& d, Framebuffer& f, const RasterOptions& o)
    : dl(d), fb(f), opt(o), setup(setup_functions(o.path)) {
  ts = o.tile_size;
  tiles_x = (f.width() + ts - 1) / ts;
  tiles_y = (f.height() + ts - 1) / ts;
  // Every binned box lies inside the framebuffer (clip_rect()), so its tiles
  // are looked up.
  tile_of_x.resize(size_t(f.width()));
  tile_of_y.resize(size_t(f.height()));
  for (int x = 0; x < f.width(); ++x) tile_of_x[size_t(x)] = x / ts;
  for (int y = 0; y < f.height(); ++y) tile_of_y[size_t(y)] = y / ts;
  // Kernels are chosen once per state, not per pixel (fast_paths_p.h); tap
  // tables live with their textures and are built once per (texture, wraps,
  // border), however many states and frames share it.
  kernels.resize(d.states().size());
  for (size_t i = 0; i < d.states().size(); ++i)
    kernels[i] = select_kernels(d.states()[i], texture_of(d.states()[i]), f.format(), o.path);
  // Never in the reference tier, which the others are tested against.
  drop_zero_alpha.assign(d.states().size(), 0);
  bool any_drop = false;
  if (o.path != RasterPath::Reference && o.drop_noop_triangles)
    for (size_t i = 0; i < d.states().size(); ++i) {
      drop_zero_alpha[i] = zero_alpha_is_noop(d.states()[i], texture_of(d.states()[i]));
      any_drop = any_drop || drop_zero_alpha[i];
    }
  // A float framebuffer must hold no -0 or NaN, and the DrawList must not be
  // able to write one (noop_fragments_p.h). The framebuffer usually knows (it
  // was cleared, or the last call could not write one); otherwise its planes
  // are scanned.
  if (f.format() == ColorFormat::Float32) {
    const Framebuffer& known = f;
    states_sign_safe = all_states_sign_safe(d);
    start_sign_clean = known.known_sign_clean();
    if (any_drop && states_sign_safe && !start_sign_clean) start_sign_clean = planes_sign_clean(known);
    if (!(states_sign_safe && start_sign_clean)) drop_zero_alpha.assign(d.states().size(), 0);
  }
  total_primitives = d.primitive_count();
}

}  // namespace detail

RasterStats rasterize(const DrawList& dl, Framebuffer& fb, const RasterOptions& options) {
  if (fb.width() != dl.width() || fb.height() != dl.height())
    throw std::invalid_argument("framebuffer is " + std::to_string(fb.width()) + "x" + std::to_string(fb.height()) +
                                " but the DrawList is " + std::to_string(dl.width()) + "x" +
                                std::to_string(dl.height()));
  if (options.tile_size < 4 || options.tile_size > kMaxTileSize)
    throw std::invalid_argument("tile size must be in 4.." + std::to_string(kMaxTileSize));
  if (options.batch_primitives < 1 || options.batch_primitives > kMaxBatchPrimitives)
    throw std::invalid_argument("batch size must be in 1..2^28 primitives");
  if (options.threads < 0 || options.threads > 1024) throw std::invalid_argument("thread count must be in 0..1024");
  enforce_fp_environment();
  const int threads = resolve_threads(options.threads);
  tbb::task_arena arena(threads);
  RasterStats stats;
  arena.execute([&] {
    detail::Frame frame(dl, fb, options);
    RasterSchedule schedule = options.schedule;
    if (schedule == RasterSchedule::Auto)
      schedule = threads > 1 ? RasterSchedule::Cells : RasterSchedule::Tiles;
    stats = schedule == RasterSchedule::Cells ? detail::rasterize_cells(frame, threads)
                                              : detail::rasterize_tiles(frame, threads);
    stats.schedule = schedule;
    if (fb.format() == ColorFormat::Float32) fb.set_known_sign_clean(frame.start_sign_clean && frame.states_sign_safe);
  });
  return stats;
}

}  // namespace refsplat
