// The machine's own ceiling on thread scaling, to read the raster's 1 -> 2
// thread numbers against (docs/performance.md).
//
// Two loops of float multiplies, run on 1..N threads at once:
//  - PortBound: eight independent chains of eight-float vectors per thread. It keeps the core's
//    multiply units busy, as the span kernels do; two threads that share a
//    physical core (SMT siblings, on the host of a virtual machine too) share
//    those units, and scale far below 2x.
//  - LatencyBound: one dependent chain per thread. It leaves the units idle
//    most of the time, so it scales to 2x even on SMT siblings.
// The ratio of the two tells whether a machine's "2 cores" are two cores.
#include <benchmark/benchmark.h>

#include <thread>

namespace {

constexpr long kSteps = 20000000;

// Eight floats a vector (GCC / Clang vector extension: AVX on x86-64, two
// NEON registers on Arm), as the span kernels' eight pixels.
typedef float Float8 __attribute__((vector_size(32)));

void BM_PortBound(benchmark::State& state) {
  const Float8 m = {1.0000001f, 1.0000001f, 1.0000001f, 1.0000001f, 1.0000001f, 1.0000001f, 1.0000001f, 1.0000001f};
  for (auto _ : state) {
    Float8 c[8];
    for (int k = 0; k < 8; ++k) c[k] = m * float(k + 1);
    for (long i = 0; i < kSteps; ++i)
      for (Float8& v : c) {
        v *= m;
        benchmark::DoNotOptimize(v);
      }
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations() * kSteps * 64);
}

void BM_LatencyBound(benchmark::State& state) {
  for (auto _ : state) {
    float v = 1.0f;
    for (long i = 0; i < kSteps; ++i) {
      v *= 1.0000001f;
      benchmark::DoNotOptimize(v);
    }
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}

const int kMaxThreads = std::thread::hardware_concurrency() > 0 ? int(std::thread::hardware_concurrency()) : 1;

}  // namespace

BENCHMARK(BM_PortBound)->DenseThreadRange(1, kMaxThreads)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatencyBound)->DenseThreadRange(1, kMaxThreads)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
