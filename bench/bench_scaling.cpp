// How a frame's cost grows with the data and the image: the tornado's |v|
// volume-rendered with texture splats, every point, in perspective, at 32^3
// to 256^3 points and 256^2 to 2048^2 pixels, on all cores. Whole frames as
// `refsplat render` draws them (SceneRenderer::render: traversal, DrawList
// generation in chunks, raster). Reports time per splat and per fragment,
// and the peak resident memory of the whole case (the volume and its
// preparation included) in MB and in bytes per grid point.
//
//   ./build/bench/bench_scaling --benchmark_format=json >scaling.json
//   python3 scripts/scaling_table.py scaling.json docs/   # the table and plot of docs/performance.md
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <fstream>
#include <string>

#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"
#include "util/bulk_allocator.h"

using namespace refsplat;

namespace {

// The process's peak resident set (VmHWM), in bytes; -1 where /proc has none.
double peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) * 1024.0;
  return -1;
}

// Starts a new peak at the present resident set (Linux: clear_refs 5).
void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

void BM_Scaling(benchmark::State& state) {
  // What the cases before this one left behind is given back first.
  bulk_release_cached();
  malloc_trim(0);
  reset_peak_rss();
  Scene s = example_scene("tornado");
  s.size = int(state.range(0));
  s.width = s.height = int(state.range(1));
  s.select_range.reset();  // every point
  s.planes.clear();
  s.projection = Projection::Perspective;
  const SceneRenderer sr(s, load_scene_volume(s));
  FrameInfo info;
  for (auto _ : state) {
    const Framebuffer fb = sr.render(0, RasterOptions{}, &info);
    benchmark::DoNotOptimize(fb.plane_f32(0));
  }
  const double points = double(info.points);
  state.counters["splats"] = double(info.splats);
  state.counters["fragments"] = double(info.fragments);
  state.counters["chunks"] = double(info.chunks);
  // Seconds per splat and per fragment (kIsIterationInvariantRate inverted).
  state.counters["s_per_splat"] = benchmark::Counter(double(info.splats), benchmark::Counter::kIsIterationInvariantRate |
                                                                              benchmark::Counter::kInvert);
  state.counters["s_per_fragment"] = benchmark::Counter(
      double(info.fragments), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  const double peak = peak_rss_bytes();
  state.counters["peak_MB"] = peak / 1e6;
  state.counters["peak_B_per_point"] = peak / points;
}

}  // namespace

// Smaller volumes first: what a case leaves in the process (the raster's
// per-thread buffers, the allocator's heap) is then never a larger case's.
BENCHMARK(BM_Scaling)
    ->Apply([](benchmark::internal::Benchmark* b) {
      for (int size : {32, 64, 128, 256})
        for (int pixels : {256, 512, 1024, 2048}) b->Args({size, pixels});
    })
    ->ArgNames({"size", "pixels"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
