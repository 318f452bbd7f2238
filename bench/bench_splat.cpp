// Whole frames of the technique scenes on the tornado at 512 x 512, 1 and 2
// threads: traversal, DrawList generation and rasterization.
#include <benchmark/benchmark.h>

#include "io/scene_volume.h"
#include "scene/examples.h"
#include "scene/names.h"
#include "splat/noise_table.h"
#include "splat/frame.h"

using namespace refsplat;

namespace {

// Renders frame 0 of the scene each iteration as `refsplat render` does
// (SceneRenderer::render: the DrawList in chunks); reports the splats (or
// bundles) and fragments per second, or DrawList primitives for lines.
void run_scene(benchmark::State& state, Scene s, bool count_primitives) {
  const int threads = int(state.range(0));
  s.threads = threads;
  s.planes.clear();
  const SceneRenderer sr(s, load_scene_volume(s));
  RasterOptions opt;
  opt.threads = threads;
  FrameInfo info;
  for (auto _ : state) {
    const Framebuffer fb = sr.render(0, opt, &info);
    benchmark::DoNotOptimize(fb.plane_f32(0));
  }
  state.counters["splats"] = double(info.splats);
  state.counters["splats/s"] = benchmark::Counter(double(info.splats), benchmark::Counter::kIsIterationInvariantRate);
  state.counters[count_primitives ? "lines/s" : "fragments/s"] = benchmark::Counter(
      double(count_primitives ? info.primitives : info.fragments), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["paired_quads"] = double(info.paired_quads);
  state.counters["build_s"] = info.build_seconds;
  state.counters["raster_s"] = info.raster_seconds;
}

// Velocity magnitude volume-rendered with texture splats, every point.
void BM_TornadoTextureSplats(benchmark::State& state) {
  Scene s = example_scene("tornado");
  s.size = 64;
  s.select_range.reset();  // every point: 262,144 splats
  run_scene(state, s, false);
}

// The texture-splat frame by the DrawList chunk budget (the second argument,
// MB; 0: the whole DrawList at once): a chunk small enough to stay in the
// caches between its generation and its raster against the default.
void BM_TornadoTextureSplatsByChunk(benchmark::State& state) {
  Scene s = example_scene("tornado");
  s.size = 64;
  s.select_range.reset();
  s.drawlist_chunk_bytes = size_t(state.range(1)) << 20;
  run_scene(state, s, false);
  state.counters["chunk_mb"] = double(state.range(1));
}

// Line bundles, 25 lines per bundle.
void BM_TornadoLineBundles(benchmark::State& state) {
  Scene s = example_scene("tornado-line-bundles");
  s.size = 64;
  run_scene(state, s, true);
}

// Textured splats, VandS.
void BM_TornadoVandS(benchmark::State& state) {
  Scene s = example_scene("tornado-vands");
  s.size = 64;
  run_scene(state, s, false);
}

// A hairy surface (the target): the tornado 64^3 |v| contour, 10
// hairs of 8 segments per selected point, the contour drawn opaque.
void BM_TornadoHairySurface(benchmark::State& state) {
  Scene s = example_scene("tornado-hairs");
  s.size = 64;
  s.threads = int(state.range(0));
  HairParams& h = s.hairs;
  h.count = 10;
  h.segments = 8;
  h.percent_norm = {1.0, 0.85, 0.7, 0.5, 0.3, 0.15, 0.0, 0.0};
  h.stiffness = {0.2, 0.2, 0.2, 0.25, 0.3, 0.4, 0.6, 1.0};
  h.opacity.clear();  // the defaults, for 8 segments
  const SceneRenderer sr(s, load_scene_volume(s));
  RasterOptions opt;
  opt.threads = s.threads;
  FrameInfo info;
  size_t segments = 0;
  for (auto _ : state) {
    const DrawList dl = sr.draw_list(0, &info);
    segments = dl.line_vertices().size() / 2;
    Framebuffer fb(dl.width(), dl.height());
    rasterize(dl, fb, opt);
    benchmark::DoNotOptimize(fb.plane_f32(0));
  }
  state.counters["points"] = double(info.splats);
  state.counters["hairs"] = double(segments / 8);
  state.counters["segments"] = double(segments);
  state.counters["segments/s"] = benchmark::Counter(double(segments), benchmark::Counter::kIsIterationInvariantRate);
}

// Noise splats on the same points as BM_TornadoTextureSplats (every point
// of the 64^3 tornado), stretched dots by the x-velocity; the issue's
// budget is that frame plus 10 %.
void BM_TornadoNoiseSplats(benchmark::State& state) {
  Scene s = example_scene("tornado-noise");
  s.size = 64;
  s.select_range.reset();
  s.opacity = example_scene("tornado").opacity;
  run_scene(state, s, false);
}

// The texture table, made once per scene: per generator (the argument).
void BM_NoiseTable(benchmark::State& state) {
  const NoiseGenerator g = NoiseGenerator(state.range(0));
  const Kernel k(KernelKind::CrawfisMax);
  NoiseTableSpec spec = noise_table_spec(NoiseParams{}, kCrawfisMaxSupport);
  spec.generator = g;
  for (auto _ : state) {
    const NoiseTable t(k, spec);
    benchmark::DoNotOptimize(t.texture(0, 0).values());
  }
  state.SetLabel(to_string(g));
}

}  // namespace

BENCHMARK(BM_TornadoNoiseSplats)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NoiseTable)->DenseRange(0, 6)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TornadoHairySurface)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TornadoTextureSplats)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TornadoTextureSplatsByChunk)
    ->ArgsProduct({{1, 2}, {0, 1, 2, 4, 8, 16, 256}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TornadoLineBundles)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TornadoVandS)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
