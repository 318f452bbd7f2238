// The same DrawLists through refsplat and through OpenGL (Mesa's llvmpipe
// here) at the same thread count, one after the other in one run, with the
// ratio. llvmpipe reads its thread count when the context is made, so run
// once per count:
//   LP_NUM_THREADS=1 ./build/bench/bench_gl
//   LP_NUM_THREADS=2 ./build/bench/bench_gl
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <memory>

#include "glreplay/gl_replay.h"
#include "raster/renderer.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"
#include "workloads.h"

using namespace refsplat;

namespace {

int threads() {
  const char* v = std::getenv("LP_NUM_THREADS");
  return v ? std::max(1, std::atoi(v)) : 2;
}

const DrawList& workload(int which) {
  static std::map<int, std::unique_ptr<DrawList>> cache;
  auto& dl = cache[which];
  if (!dl) {
    switch (which) {
      case 0:
        dl = std::make_unique<DrawList>(bench::textured_quads_workload());
        break;
      case 1:
        dl = std::make_unique<DrawList>(bench::lines_workload(true));
        break;
      case 2:
        dl = std::make_unique<DrawList>(bench::lines_workload(false));
        break;
      case 3: {
        Scene s = example_scene("tornado");
        s.size = 64;
        s.select_range.reset();
        s.planes.clear();
        dl = std::make_unique<DrawList>(SceneRenderer(s, load_scene_volume(s)).draw_list(0));
        break;
      }
      default: {
        // The technique scenes as bench_splat draws them (raster only here).
        Scene s = example_scene(which == 4 ? "tornado-line-bundles" : "tornado-vands");
        s.size = 64;
        dl = std::make_unique<DrawList>(SceneRenderer(s, load_scene_volume(s)).draw_list(0));
        break;
      }
    }
  }
  return *dl;
}

const char* kNames[] = {"T", "L_smooth", "L_aliased", "tornado64_texture_splats", "tornado64_line_bundles",
                        "tornado64_vands"};

void run_refsplat(benchmark::State& state, ColorFormat format) {
  const DrawList& dl = workload(int(state.range(0)));
  Framebuffer fb(dl.width(), dl.height(), format);
  RasterOptions opt;
  opt.threads = threads();
  for (auto _ : state) rasterize(dl, fb, opt);
  state.SetLabel(std::string(kNames[state.range(0)]) + ", " + to_string(format) + ", threads " + std::to_string(threads()));
}

void BM_refsplat_unorm8(benchmark::State& state) { run_refsplat(state, ColorFormat::Unorm8); }
void BM_refsplat_float(benchmark::State& state) { run_refsplat(state, ColorFormat::Float32); }

void BM_gl(benchmark::State& state) {
  const DrawList& dl = workload(int(state.range(0)));
  static std::unique_ptr<GlReplayer> gl;
  try {
    if (!gl) gl = std::make_unique<GlReplayer>(512, 512);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(gl->replay(dl).data());
  state.SetLabel(std::string(kNames[state.range(0)]) + ", " + gl->renderer() + ", LP_NUM_THREADS " + std::to_string(threads()));
}

}  // namespace

BENCHMARK(BM_refsplat_float)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_refsplat_unorm8)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_gl)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
