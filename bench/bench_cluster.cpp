// Cluster jobs as a user runs them (docs/clusters.md): `mpirun -np N
// refsplat ...` as a child process, timed wall-clock, best of the
// repetitions. Every rank runs one raster thread, so N ranks use N cores.
// The time is the job's own as refsplat reports it (mpirun's launch is
// given apart, as wall_s).
//   ./build/bench/bench_cluster --benchmark_repetitions=3
// Frame jobs report frames per second; bricked frames the bytes the
// direct-send moved between ranks; BM_FoldLayers the fold's cost per pixel.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "cluster/bricks.h"

namespace {

namespace fs = std::filesystem;

const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("refsplat-bench-cluster-" + std::to_string(::getpid()));
    fs::create_directories(d);
    // The 128^3 tornado, for the bricked frames.
    std::ofstream(d / "tornado128.json") << R"({"data": {"procedural": "tornado", "size": 128}})";
    return d;
  }();
  return dir;
}

// Runs the command; returns its standard output. Throws when it fails.
std::string run(const std::string& cmd) {
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + cmd);
  std::string out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  if (::pclose(p) != 0) throw std::runtime_error(cmd + " failed:\n" + out);
  return out;
}

// refsplat under mpirun, each rank started through `wrapper` if one is given.
std::string mpirun(int ranks, const std::string& wrapper = "") {
  return "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " + wrapper +
         (wrapper.empty() ? "" : " ") + REFSPLAT_CLI;
}

const char* const kExamples[] = {"tornado", "tornado-vands", "tornado-line-bundles"};
constexpr int kFrames = 32;  // two 16-frame loops

void BM_FrameJob(benchmark::State& state) {
  const char* example = kExamples[state.range(0)];
  const int ranks = int(state.range(1));
  const fs::path out = scratch() / (std::string(example) + "-" + std::to_string(ranks));
  fs::create_directories(out);
  const std::string cmd = mpirun(ranks) + " animate --example " + example + " --frames " + std::to_string(kFrames) +
                          " --threads 1 -q -o " + (out / "f_%02d.png").string();
  double wall = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string text = run(cmd);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The job's own time, from the start of the command in every rank to
    // rank 0's summary ("16 frames on 2 ranks in 1.67 s"): it leaves out
    // mpirun's launch (some 0.45 s here), which is the launcher's.
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(R"(frames(?: on \d+ ranks)? in ([0-9.]+) s)")))
      throw std::runtime_error("no summary in:\n" + text);
    state.SetIterationTime(std::stod(m[1]));
  }
  state.SetLabel(example);
  state.counters["frames/s"] = benchmark::Counter(kFrames, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["wall_s"] = wall;  // with the launch
}

// The same frames as BM_FrameJob on 2 ranks, drawn by two plain processes
// at once (--shard 0/2 and 1/2, no MPI): what the machine gives two
// processes, against which the job's own overhead shows.
void BM_FrameShards(benchmark::State& state) {
  const char* example = kExamples[state.range(0)];
  const fs::path out = scratch() / (std::string(example) + "-shards");
  fs::create_directories(out);
  std::string cmd = "(";
  for (int k = 0; k < 2; ++k)
    cmd += std::string(REFSPLAT_CLI) + " animate --example " + example + " --frames " + std::to_string(kFrames) +
           " --threads 1 -q --shard " + std::to_string(k) + "/2 -o " + (out / "f_%02d.png").string() + " & ";
  cmd += "wait)";
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    run(cmd);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.SetLabel(example);
}

// A 128^3 tornado frame (512^2, scalar splats) in 64 bricks, each rank
// reading only its bricks' windows (range(1) = 0) or the whole volume (1).
// peak_MB is the largest rank's peak resident memory (/usr/bin/time).
void BM_BrickedFrame(benchmark::State& state) {
  const int ranks = int(state.range(0));
  const bool whole = state.range(1) != 0;
  const std::string cmd = mpirun(ranks, "/usr/bin/time -f 'peak %M KB'") + " render " +
                          (scratch() / "tornado128.json").string() + " --bricks 64 --threads 1" +
                          (whole ? " --whole-volume" : "") + " -o " +
                          (scratch() / ("bricked" + std::to_string(ranks) + ".png")).string();
  double sent = 0, exchange = 0, fold = 0, peak = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string text = run(cmd);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    // "  rank R: ... wait W s, exchange X s, fold Y s; sent Z MB, ..."
    const std::regex line(R"(exchange ([0-9.]+) s, fold ([0-9.]+) s; sent ([0-9.]+) MB)");
    sent = exchange = fold = 0;
    for (std::sregex_iterator m(text.begin(), text.end(), line), end; m != end; ++m) {
      exchange = std::max(exchange, std::stod((*m)[1]));
      fold = std::max(fold, std::stod((*m)[2]));
      sent += std::stod((*m)[3]);
    }
    const std::regex kb(R"(peak ([0-9]+) KB)");
    peak = 0;
    for (std::sregex_iterator m(text.begin(), text.end(), kb), end; m != end; ++m)
      peak = std::max(peak, std::stod((*m)[1]) / 1024);
  }
  state.SetLabel(whole ? "whole volume" : "windows");
  state.counters["peak_MB"] = peak;
  state.counters["MB_exchanged"] = sent;
  state.counters["exchange_s"] = exchange;  // the slowest rank's
  state.counters["fold_s"] = fold;
}

// The fold alone, in one process: 16 layers covering a 1024^2 frame,
// folded over it. Items are pixel-layers (one layer folded into one pixel).
void BM_FoldLayers(benchmark::State& state) {
  constexpr int kSize = 1024, kLayers = 16;
  refsplat::Framebuffer fb(kSize, kSize);
  std::vector<refsplat::Layer> layers(kLayers);
  std::vector<const refsplat::Layer*> order;
  for (int i = 0; i < kLayers; ++i) {
    layers[size_t(i)].brick = i;
    layers[size_t(i)].rect = {0, 0, kSize, kSize};
    layers[size_t(i)].add.assign(4 * size_t(kSize) * kSize, 0.01f * float(i));
    layers[size_t(i)].keep.assign(4 * size_t(kSize) * kSize, 0.9f);
    order.push_back(&layers[size_t(i)]);
  }
  for (auto _ : state) {
    refsplat::fold_layers(fb, order, 0, kSize);
    benchmark::DoNotOptimize(fb.plane_f32(0));
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * kLayers * kSize * kSize);
}
BENCHMARK(BM_FoldLayers)->Unit(benchmark::kMillisecond);

// Best of the repetitions: this machine's timings wander by 10 % from run
// to run, and the best is the one least disturbed.
double best(const std::vector<double>& v) { return v.empty() ? 0 : *std::min_element(v.begin(), v.end()); }

BENCHMARK(BM_FrameJob)
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->UseManualTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->ComputeStatistics("best", best);
BENCHMARK(BM_FrameShards)
    ->DenseRange(0, 2)
    ->UseManualTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->ComputeStatistics("best", best);
BENCHMARK(BM_BrickedFrame)
    ->ArgsProduct({{1, 2, 4}, {0, 1}})
    ->UseManualTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->ComputeStatistics("best", best);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove_all(scratch(), ec);
  return 0;
}
