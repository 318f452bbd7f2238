// Raster core throughput on the T (textured quads) and L (lines) workloads,
// for 1 and 2 threads, fast and reference paths.
#include <benchmark/benchmark.h>

#include "raster/renderer.h"
#include "workloads.h"

using namespace refsplat;

namespace {

void run(benchmark::State& state, const DrawList& dl, bool reference, const char* unit, double units) {
  Framebuffer fb(dl.width(), dl.height());
  RasterOptions opt;
  opt.threads = int(state.range(0));
  if (reference) opt.path = RasterPath::Reference;
  RasterStats st;
  for (auto _ : state) {
    st = rasterize(dl, fb, opt);
    benchmark::DoNotOptimize(fb.plane_f32(0));
  }
  state.counters["fragments/s"] = benchmark::Counter(double(st.fragments), benchmark::Counter::kIsIterationInvariantRate);
  state.counters[unit] = benchmark::Counter(units, benchmark::Counter::kIsIterationInvariantRate);
}

const DrawList& T() {
  static const DrawList dl = bench::textured_quads_workload();
  return dl;
}
const DrawList& L(bool smooth) {
  static const DrawList s = bench::lines_workload(true), a = bench::lines_workload(false);
  return smooth ? s : a;
}

void BM_T_TexturedQuads(benchmark::State& s) { run(s, T(), false, "quads/s", 262144); }
void BM_T_TexturedQuads_Reference(benchmark::State& s) { run(s, T(), true, "quads/s", 262144); }
void BM_L_SmoothLines(benchmark::State& s) { run(s, L(true), false, "lines/s", 2e6); }
void BM_L_AliasedLines(benchmark::State& s) { run(s, L(false), false, "lines/s", 2e6); }

}  // namespace

BENCHMARK(BM_T_TexturedQuads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_T_TexturedQuads_Reference)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_L_SmoothLines)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_L_AliasedLines)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
