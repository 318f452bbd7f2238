// `refsplat gallery noise-splats`: the thesis's figures 8-2 to 8-23: each
// generator's texture series and a composited layer of constant data, the
// tornado and the gravity / sines pair with noise, coloured dots, and the
// combined icon-and-noise table.
#include <fmt/core.h>

#include <algorithm>

#include "gallery_p.h"
#include "scene/examples.h"
#include "scene/names.h"
#include "splat/frame.h"
#include "splat/noise_splats.h"
#include "volume/procedural.h"

namespace refsplat {

namespace {

// A 10 x 10 x 1 grid of constant data: density 1, noise `amount` (0..1).
Volume layer(float amount) {
  Volume v(Grid::regular({10, 10, 1}));
  v.add_scalar("density", std::vector<float>(100, 1.0f));
  v.add_scalar("amount", std::vector<float>(100, amount));
  return v;
}

Scene layer_scene(NoiseGenerator g, int columns, int size, int threads) {
  Scene s;
  s.technique = Technique::NoiseSplats;
  s.scalar = "density";
  s.colormap = "cold-to-hot";
  s.range = std::make_pair(0.0f, 2.0f);  // the density's colour: green
  s.opacity = {{0.0f, 0.5f}, {2.0f, 0.5f}};
  s.noise.field = "amount";
  s.noise.range = std::make_pair(0.0f, 1.0f);
  s.noise.generator = g;
  s.noise.columns = columns;
  s.noise.sparkle = false;
  s.noise.max_dots = 16;
  s.noise.granularity = 2.0;
  s.noise.texture_size = 48;
  s.width = s.height = size;
  s.threads = threads;
  return s;
}

Panel layer_panel(const std::string& label, const Scene& s) {
  return Panel{label, SceneRenderer(s, layer(1.0f)).render(0, RasterOptions{})};
}

// The dots alone of the 10 x 10 layer: every splat's pattern painted white
// on black at its place (the thesis's figure 8-13).
Panel dots_panel(const std::string& label, const Scene& s, int size) {
  const Kernel k(s.kernel);
  const NoiseTable t(k, noise_table_spec(s.noise, s.texture_extent));
  std::vector<Dot> all;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const int col = noise_column(s.seed, Octree::point_id(i, j, 0), 0, s.noise.columns, false, 16);
      for (Dot d : t.dots(s.noise.rows - 1, col)) {
        d.position += glm::dvec2(i - 4.5, j - 4.5);
        all.push_back(d);
      }
    }
  const double half = 6.5;  // grid units shown either side of the layer's centre
  const int n = size;
  std::vector<float> image(size_t(n) * size_t(n), 0.0f);
  paint_dots(image, n, half, all, s.noise.granularity * (2 * s.texture_extent / s.noise.texture_size) / (2 * half / n));
  std::vector<float> flipped(image.size());  // texture rows go up, image rows down
  for (int y = 0; y < n; ++y) std::copy_n(image.begin() + ptrdiff_t(y) * n, n, flipped.begin() + ptrdiff_t(n - 1 - y) * n);
  return Panel{label, channel_image(flipped, n, size)};
}

// A generator's series: one texture per row (every other row), channel `which`.
std::vector<Panel> series(NoiseGenerator g, bool opacity, int size) {
  const Kernel k(KernelKind::CrawfisMax);
  NoiseTableSpec spec;
  spec.generator = g;
  spec.rows = 8;
  spec.columns = 3;
  spec.max_dots = 24;
  spec.resolution = 64;
  spec.granularity = 2.0;
  spec.max_amplitude = 1.0;
  const NoiseTable t(k, spec);
  std::vector<Panel> out;
  for (int r = 1; r < 8; r += 2) {
    const std::string label = g == NoiseGenerator::WhiteNoise ? fmt::format("amplitude {:.2f}", t.amplitude(r))
                                                              : fmt::format("{} dots asked, {} placed", t.expected_dots(r),
                                                                            t.dots(r, 0).size());
    std::vector<float> v = opacity ? t.opacity(r, 0) : t.intensity(r, 0);
    std::vector<float> flipped(v.size());
    for (int y = 0; y < 64; ++y) std::copy_n(v.begin() + y * 64, 64, flipped.begin() + (63 - y) * 64);
    out.push_back(Panel{label, channel_image(flipped, 64, size)});
  }
  return out;
}

// The gravity potential as the density, the sines as the noise (8-5, 8-10, 8-21).
Volume gravity_and_sines(int n) {
  Volume v = gravity_volume(n);
  const Volume s = sines_volume(n);
  v.add(s.field("sines"));
  return v;
}

}  // namespace

void noise_gallery(int size, int threads, Sheets& sheet) {
  if (sheet.take()) {
    std::vector<Panel> p = series(NoiseGenerator::WhiteNoise, true, size);
    Scene s = layer_scene(NoiseGenerator::WhiteNoise, 4, size, threads);
    s.noise.max_amplitude = 1.0;
    p.push_back(layer_panel("8-3: a composited layer, amplitude 1", s));
    sheet("white-noise", "Modulated white noise: the noisy footprint by amplitude (8-1, 8-2) and a layer (8-3)", p, 5);
  }
  if (sheet.take()) {
    std::vector<Panel> p = series(NoiseGenerator::RandomDots, false, size);
    p.push_back(layer_panel("8-7: one texture per row", layer_scene(NoiseGenerator::RandomDots, 1, size, threads)));
    p.push_back(layer_panel("8-8: three columns", layer_scene(NoiseGenerator::RandomDots, 3, size, threads)));
    sheet("random-dots", "Random dots: the intensity masks (8-6) and layers of one and three columns (8-7, 8-8)", p, 6);
  }
  if (sheet.take()) {
    std::vector<Panel> p = series(NoiseGenerator::WeightedPoisson, false, size);
    const Scene w = layer_scene(NoiseGenerator::WeightedPoisson, 3, size, threads);
    const Scene u = layer_scene(NoiseGenerator::Poisson, 3, size, threads);
    p.push_back(layer_panel("8-12: weighted Poisson layer", w));
    p.push_back(dots_panel("8-13: its dots alone", w, size));
    p.push_back(dots_panel("unweighted Poisson: dots alone", u, size));
    sheet("poisson", "Weighted Poisson discs (8-11), composited (8-12) and as dots (8-13), beside unweighted ones", p, 7);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    for (const auto& [g, fig] : {std::pair{NoiseGenerator::DitherThreshold, "8-14, 8-15: threshold 1/2 over h"},
                                 std::pair{NoiseGenerator::DitherIncrement, "8-16, 8-17: increment times h"}}) {
      for (Panel& q : series(g, false, size)) p.push_back(std::move(q));
      const Scene s = layer_scene(g, 3, size, threads);
      p.push_back(layer_panel(fig, s));
      p.push_back(dots_panel("dots alone", s, size));
    }
    sheet("dithering", "Mitchell's jittered dithering, both weightings: series and layers (8-14 to 8-17)", p, 6);
  }
  if (sheet.take()) {
    std::vector<Panel> p = series(NoiseGenerator::Stretched, false, size);
    const Scene s = layer_scene(NoiseGenerator::Stretched, 3, size, threads);
    p.push_back(layer_panel("8-19: composited", s));
    p.push_back(dots_panel("dots alone", s, size));
    sheet("stretched", "Stretched uniform points (8-18) and their composite (8-19)", p, 6);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    Scene base = example_scene("tornado-noise");
    base.width = base.height = size;
    base.threads = threads;
    base.planes.clear();
    const std::pair<NoiseGenerator, const char*> gens[] = {{NoiseGenerator::WhiteNoise, "8-4: modulated noise"},
                                                           {NoiseGenerator::RandomDots, "8-9: random dots"},
                                                           {NoiseGenerator::Stretched, "8-20: stretched dots"}};
    for (const auto& [g, label] : gens) {
      Scene s = base;
      s.noise.generator = g;
      p.push_back(render_panel(label, s));
    }
    Scene colored = base;
    colored.noise.generator = NoiseGenerator::DitherIncrement;
    colored.noise.color_by = "height";
    p.push_back(render_panel("8-22: dots coloured by height", colored));
    sheet("tornado", "The tornado: |v| volume-rendered, the positive x-velocity as noise (8-4, 8-9, 8-20, 8-22)", p, 4);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    Scene s;
    s.technique = Technique::NoiseSplats;
    s.scalar = "potential";
    s.colormap = "cold-to-hot";
    s.noise.field = "sines";
    s.noise.max_dots = 10;
    s.noise.granularity = 3;
    s.projection = Projection::Perspective;
    s.eye = glm::dvec3(2.4, -1.6, 1.8);
    s.up = {0, 0, 1};
    s.width = s.height = size;
    s.threads = threads;
    const Volume v = gravity_and_sines(24);
    const auto r = value_range(v.field("potential"));
    s.opacity = {{r->first, 0.3f}, {0.5f * (r->first + r->second), 0.12f}, {r->second, 0.02f}};
    for (const auto& [g, label] : {std::pair{NoiseGenerator::WhiteNoise, "8-5: modulated noise"},
                                   std::pair{NoiseGenerator::RandomDots, "8-10: random dots"},
                                   std::pair{NoiseGenerator::Stretched, "8-21: stretched dots"}}) {
      Scene t = s;
      t.noise.generator = g;
      p.push_back(Panel{label, SceneRenderer(t, v).render(0, RasterOptions{})});
    }
    sheet("gravity-sines", "Gravity potential as density, a sum of sines as noise (8-5, 8-10, 8-21)", p, 3);
  }
  if (sheet.take()) {
    // 8-23: one texture of the combined table, and the tornado with it.
    const Kernel k(KernelKind::CrawfisMax);
    IconTableParams icons;
    NoiseTableSpec noise;
    noise.max_dots = 14;
    noise.granularity = 1.5;
    const CombinedNoiseTable table(k, icons, noise);
    std::vector<Panel> p;
    for (int r : {0, 4, 7}) {
      const Texture& t = *table.shared_texture(icons.foreshortening - 1, r, 0);
      std::vector<float> v(size_t(t.width()) * size_t(t.height()));
      for (int y = 0; y < t.height(); ++y)
        for (int x = 0; x < t.width(); ++x)
          v[size_t(t.height() - 1 - y) * size_t(t.width()) + size_t(x)] = t.texel(x, y, 0) * t.texel(x, y, 1);
      p.push_back(Panel{fmt::format("noise row {}", r), channel_image(v, t.width(), size)});
    }
    Scene s = example_scene("tornado-noise");
    s.size = 16;
    s.noise.icons = true;
    s.noise.color_by = "height";
    s.width = s.height = size;
    s.threads = threads;
    s.planes.clear();
    p.push_back(render_panel("icons, dots and |v|", s));
    sheet("combined", "Textured Splats and Noise Splats combined: icons and dots in one table (8-23)", p, 4);
  }
}

}  // namespace refsplat
