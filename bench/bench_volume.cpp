// Octree build and back-to-front traversal with selection on the tornado,
// 64^3 and 256^3, 1 and 2 threads: ns per grid point.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "volume/procedural.h"
#include "volume/traversal.h"

using namespace refsplat;

namespace {

const Volume& tornado(int n) {
  static std::map<int, std::unique_ptr<Volume>> cache;
  auto& v = cache[n];
  if (!v) v = std::make_unique<Volume>(tornado_volume(n));
  return *v;
}

void BM_OctreeBuild(benchmark::State& state) {
  const Volume& v = tornado(int(state.range(0)));
  const Field& m = v.field("magnitude");
  for (auto _ : state) {
    Octree o(v.grid(), {&m}, int(state.range(1)));
    benchmark::DoNotOptimize(o.top_level());
  }
  state.counters["ns/point"] = benchmark::Counter(double(v.grid().point_count()) * 1e-9,
                                                  benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void traverse(benchmark::State& state, DrawOrder order) {
  const Volume& v = tornado(int(state.range(0)));
  const Field& m = v.field("magnitude");
  const Octree o(v.grid(), {&m});
  Camera cam({2.2, 1.7, 2.9}, {0.5, 0.5, 0.5}, {0, 1, 0}, Projection::Perspective, 512, 512);
  Selection sel;
  sel.require(v.field("velocity")).value_range(m, 0.1f, 1.0f);  // about 60 % of the points
  size_t selected = 0;
  std::vector<uint32_t> out;  // reused from frame to frame, as a frame loop would
  for (auto _ : state) {
    back_to_front(o, cam, sel, order, int(state.range(1)), out);
    selected = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["selected"] = double(selected);
  state.counters["ns/point"] = benchmark::Counter(double(v.grid().point_count()) * 1e-9,
                                                  benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_TraverseOctreeOrder(benchmark::State& s) { traverse(s, DrawOrder::Octree); }
void BM_TraverseDepthSorted(benchmark::State& s) { traverse(s, DrawOrder::DepthSorted); }

}  // namespace

BENCHMARK(BM_OctreeBuild)->Args({64, 1})->Args({64, 2})->Args({256, 1})->Args({256, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraverseOctreeOrder)->Args({64, 1})->Args({64, 2})->Args({256, 1})->Args({256, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraverseDepthSorted)->Args({64, 1})->Args({64, 2})->Args({256, 1})->Args({256, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
