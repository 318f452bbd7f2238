// Scalar splatting end to end: tornado 64^3, velocity magnitude
// volume-rendered with texture splats at 512 x 512, 1 and 2 threads.
#include <benchmark/benchmark.h>

#include "splat/frame.h"

using namespace refsplat;

namespace {

Scene tornado64(int threads) {
  Scene s = example_scene("tornado");
  s.size = 64;
  s.select_range.reset();  // every point: 262,144 splats
  s.planes.clear();
  s.threads = threads;
  return s;
}

void BM_TornadoTextureSplats(benchmark::State& state) {
  const int threads = int(state.range(0));
  const SceneRenderer sr(tornado64(threads));
  RasterOptions opt;
  opt.threads = threads;
  FrameInfo info;
  RasterStats rs;
  for (auto _ : state) {
    const DrawList dl = sr.draw_list(0, &info);
    Framebuffer fb(dl.width(), dl.height());
    rs = rasterize(dl, fb, opt);
    benchmark::DoNotOptimize(fb.plane_f32(0));
  }
  state.counters["splats/s"] = benchmark::Counter(double(info.splats), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["fragments/s"] = benchmark::Counter(double(rs.fragments), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_TornadoTextureSplats)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

namespace {

// Line bundles: tornado 64^3, 25 lines per bundle, 512 x 512.
void BM_TornadoLineBundles(benchmark::State& state) {
  const int threads = int(state.range(0));
  Scene s = example_scene("tornado-line-bundles");
  s.size = 64;
  s.threads = threads;
  s.planes.clear();
  const SceneRenderer sr(s);
  RasterOptions opt;
  opt.threads = threads;
  FrameInfo info;
  RasterStats rs;
  for (auto _ : state) {
    const DrawList dl = sr.draw_list(0, &info);
    Framebuffer fb(dl.width(), dl.height());
    rs = rasterize(dl, fb, opt);
    benchmark::DoNotOptimize(fb.plane_f32(0));
  }
  state.counters["bundles"] = double(info.splats);
  state.counters["lines/s"] = benchmark::Counter(double(rs.primitives), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_TornadoLineBundles)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();


namespace {

// Textured splats: tornado 64^3, VandS, 512 x 512.
void BM_TornadoVandS(benchmark::State& state) {
  const int threads = int(state.range(0));
  Scene s = example_scene("tornado-vands");
  s.size = 64;
  s.threads = threads;
  s.planes.clear();
  const SceneRenderer sr(s);
  RasterOptions opt;
  opt.threads = threads;
  FrameInfo info;
  RasterStats rs;
  for (auto _ : state) {
    const DrawList dl = sr.draw_list(0, &info);
    Framebuffer fb(dl.width(), dl.height());
    rs = rasterize(dl, fb, opt);
    benchmark::DoNotOptimize(fb.plane_f32(0));
  }
  state.counters["splats/s"] = benchmark::Counter(double(info.splats), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["fragments/s"] = benchmark::Counter(double(rs.fragments), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_TornadoVandS)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
