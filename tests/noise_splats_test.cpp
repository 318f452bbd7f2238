// Noise Splats (thesis chapter 8): what the chapter only looks at, measured
// with stated tolerances (the numbers are in docs/noise-splats.md): dot
// counts per generator, the Poisson distance, the stretch's inverse, the
// white noise's mean and variance after compositing, the evenness of
// composited dots; then determinism, the sparkle loop, goldens and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "io/image_hash.h"
#include "io/scene_file.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "scene/names.h"
#include "splat/frame.h"
#include "splat/noise_splats.h"
#include "scene_test_util.h"
#include "test_util.h"
#include "util/pinned_math.h"
#include "volume/octree.h"

using namespace refsplat;

namespace {

const NoiseGenerator kDotGenerators[] = {NoiseGenerator::RandomDots,      NoiseGenerator::Poisson,
                                         NoiseGenerator::WeightedPoisson, NoiseGenerator::DitherThreshold,
                                         NoiseGenerator::DitherIncrement, NoiseGenerator::Stretched};

NoiseTableSpec spec_for(NoiseGenerator g, int max_dots = 40, int resolution = 64, double granularity = 1.0) {
  NoiseTableSpec s;
  s.generator = g;
  s.rows = 8;
  s.columns = 4;
  s.max_dots = max_dots;
  s.resolution = resolution;
  s.granularity = granularity;
  return s;
}

TEST(NoiseSplats, ConstructiveGeneratorsPlaceExactlyTheDotsAskedAndRowsArePrefixes) {
  const Kernel k(KernelKind::CrawfisMax);
  for (NoiseGenerator g : {NoiseGenerator::RandomDots, NoiseGenerator::Poisson, NoiseGenerator::WeightedPoisson,
                           NoiseGenerator::Stretched}) {
    const NoiseTable t(k, spec_for(g));
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 8; ++r) {
        const auto& d = t.dots(r, c);
        ASSERT_EQ(int(d.size()), t.expected_dots(r)) << to_string(g);
        for (size_t i = 0; i < d.size(); ++i) {
          EXPECT_LT(glm::length(d[i].position), k.support()) << to_string(g);
          if (r > 0 && i < t.dots(r - 1, c).size()) {
            EXPECT_EQ(d[i].position, t.dots(r - 1, c)[i].position);
          }
        }
      }
    EXPECT_EQ(t.expected_dots(0), 0);
    EXPECT_EQ(t.expected_dots(7), 40);
    EXPECT_NE(t.dots(7, 0)[0].position, t.dots(7, 1)[0].position) << "columns are independent";
  }
}

// The thesis says dithering's count is hard to control (8.2.4): the error
// per generator, over 4 columns x 7 rows with dots, stated as a tolerance.
TEST(NoiseSplats, DotCountsAgainstTheExpectedPerGenerator) {
  const Kernel k(KernelKind::CrawfisMax);
  std::printf("generator          mean |actual - expected| / expected   worst\n");
  for (NoiseGenerator g : kDotGenerators) {
    const NoiseTable t(k, spec_for(g));
    double sum = 0, worst = 0;
    int n = 0;
    for (int c = 0; c < 4; ++c)
      for (int r = 1; r < 8; ++r) {
        const double e = t.expected_dots(r), a = double(t.dots(r, c).size());
        const double err = std::fabs(a - e) / e;
        sum += err, worst = std::max(worst, err), ++n;
      }
    std::printf("%-18s %6.1f %%                                %6.1f %%\n", to_string(g), 100 * sum / n, 100 * worst);
    const bool dither = g == NoiseGenerator::DitherThreshold || g == NoiseGenerator::DitherIncrement;
    if (!dither) {
      EXPECT_EQ(sum, 0.0) << to_string(g);
    }
    // Dithering: as measured (docs/noise-splats.md), the threshold variant
    // loses most of its potential at the footprint's edge.
    if (g == NoiseGenerator::DitherThreshold) {
      EXPECT_LT(sum / n, 0.9);
    }
    if (g == NoiseGenerator::DitherIncrement) {
      EXPECT_LT(sum / n, 0.45);
    }
  }
}

TEST(NoiseSplats, PoissonDotsKeepTheirDistanceInEveryTexture) {
  const Kernel k(KernelKind::CrawfisMax);
  for (NoiseGenerator g : {NoiseGenerator::Poisson, NoiseGenerator::WeightedPoisson}) {
    const NoiseTable t(k, spec_for(g, 60));
    for (int r = 0; r < 8; ++r)
      for (int c = 0; c < 4; ++c) {
        const auto& d = t.dots(r, c);
        for (size_t j = 1; j < d.size(); ++j) {
          EXPECT_GT(d[j].spacing, 0.0);
          for (size_t i = 0; i < j; ++i)
            ASSERT_GE(glm::length(d[j].position - d[i].position), d[j].spacing * (1 - 1e-12))
                << to_string(g) << " row " << r << " column " << c << " dots " << i << ", " << j;
        }
        // Unweighted: no two dots closer than the last spacing, which is
        // within a factor 3 of the hexagonal packing distance of n dots.
        if (g == NoiseGenerator::Poisson && d.size() > 1) {
          const double hex = std::sqrt(2 * pm::kPi * k.support() * k.support() / (std::sqrt(3.0) * double(d.size())));
          EXPECT_GT(d.back().spacing, hex / 3) << "row " << r;
        }
      }
  }
}

TEST(NoiseSplats, StretchInverseMatchesTheGaussianClosedForm) {
  const double sigma = 0.55, R = 1.556227804798694;
  const RadialStretch numeric([&](double r) { return r < R ? std::exp(-r * r / (2 * sigma * sigma)) : 0.0; }, R);
  double worst = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double rho = i / 1000.0;
    worst = std::max(worst, std::fabs(numeric.radius(rho) - gaussian_stretch_radius(rho, sigma, R)));
  }
  EXPECT_LT(worst, 2e-4 * R);
  EXPECT_EQ(gaussian_stretch_radius(0, sigma, R), 0.0);
  EXPECT_NEAR(gaussian_stretch_radius(1, sigma, R), R, 1e-12);
  // The thesis's form sqrt(ln(4 / (4 - 4 k rho^2 + k^2 rho^4))) for sigma = 1.
  const double k2 = 2 * (1 - std::exp(-R * R / 2));
  for (double rho : {0.1, 0.5, 0.9}) {
    const double q = 4 - 4 * k2 * rho * rho + k2 * k2 * std::pow(rho, 4);
    EXPECT_NEAR(gaussian_stretch_radius(rho, 1.0, R), std::sqrt(std::log(4 / q)), 1e-12);
  }
  // Stretched dots follow the weight: the share within radius r is the
  // weighted area's share (Kolmogorov-Smirnov distance over 20,000 dots).
  const Kernel kern(KernelKind::CrawfisMax);
  const RadialWeight w = [&](double r) { return kern.footprint(r) / kern.footprint(0); };
  const RadialStretch cm(w, kern.support());
  SplatRng rng(5, 0, RngPurpose::NoiseTable);
  const auto dots = stretched_dots(rng, 20000, [&](double rho) { return cm.radius(rho); });
  std::vector<double> radii;
  for (const Dot& d : dots) radii.push_back(glm::length(d.position));
  std::sort(radii.begin(), radii.end());
  double ks = 0, cum = 0, prev_r = 0;
  size_t at = 0;
  double total = 0;
  for (int i = 1; i <= 4000; ++i) total += w((i - 0.5) / 4000 * kern.support()) * (i - 0.5) / 4000 * kern.support();
  for (int i = 1; i <= 4000; ++i) {
    const double r = i / 4000.0 * kern.support();
    cum += w(0.5 * (r + prev_r)) * 0.5 * (r + prev_r) / total;
    prev_r = r;
    while (at < radii.size() && radii[at] <= r) ++at;
    ks = std::max(ks, std::fabs(double(at) / radii.size() - cum));
  }
  EXPECT_LT(ks, 0.015);
}

// The dots of a 10 x 10 grid of splats of the last row, counted in cells of
// a quarter grid unit (finer than the grid, which a cell of one unit would
// average away) away from the grid's edge, summed over 64 frames in which
// every splat draws one of the table's 64 columns (so that the count is the
// composite's expected density, not one pattern's luck): the coefficient of
// variation (std / mean) of the counts.
double composited_dot_cv(const NoiseTable& t, double splat_size) {
  const int row = t.spec().rows - 1, cells_per_unit = 4, side = 6 * cells_per_unit;
  std::vector<double> cells(size_t(side) * size_t(side), 0);
  for (int frame = 0; frame < 256; ++frame)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        const int col = noise_column(1, Octree::point_id(i, j, 0), frame, t.spec().columns, true, 256);
        for (const Dot& d : t.dots(row, col)) {
          const glm::dvec2 p = (glm::dvec2(i, j) + splat_size * d.position - 2.0) * double(cells_per_unit);
          const int cx = int(std::floor(p.x)), cy = int(std::floor(p.y));
          if (cx >= 0 && cx < side && cy >= 0 && cy < side) cells[size_t(cy * side + cx)] += 1;
        }
      }
  double mean = 0, var = 0;
  for (double c : cells) mean += c / double(cells.size());
  for (double c : cells) var += (c - mean) * (c - mean) / double(cells.size());
  return std::sqrt(var) / mean;
}

// The generators built to composite evenly (weighted Poisson, stretched)
// beat the unweighted ones at the thesis's overlap (splat size 1: the
// footprint reaches 1.56 grid units) and at one that is no multiple of one
// half (1.3). Both dithering variants composite worse than either, as the
// thesis saw ("regular patterns are clearly visible", 8.2.4): their counts
// vary from texture to texture and the diffused potential drifts the dots
// downstream of where it was deposited. Measured, not asserted.
TEST(NoiseSplats, WeightedGeneratorsCompositeMoreEvenlyThanUnweightedOnes) {
  const Kernel k(KernelKind::CrawfisMax);
  std::printf("generator          CV at splat size 1.0   CV at 1.3\n");
  double unweighted_best[2] = {1e9, 1e9}, weighted_worst[2] = {0, 0};
  for (NoiseGenerator g : kDotGenerators) {
    NoiseTableSpec s = spec_for(g, 80, 128, 1.0);
    s.columns = 64;
    const NoiseTable t(k, s);
    const double cv[2] = {composited_dot_cv(t, 1.0), composited_dot_cv(t, 1.3)};
    std::printf("%-18s %6.3f                 %6.3f\n", to_string(g), cv[0], cv[1]);
    for (int i = 0; i < 2; ++i) {
      if (g == NoiseGenerator::WeightedPoisson || g == NoiseGenerator::Stretched) weighted_worst[i] = std::max(weighted_worst[i], cv[i]);
      if (g == NoiseGenerator::RandomDots || g == NoiseGenerator::Poisson) unweighted_best[i] = std::min(unweighted_best[i], cv[i]);
    }
  }
  for (int i = 0; i < 2; ++i) EXPECT_LT(weighted_worst[i], 0.85 * unweighted_best[i]) << (i ? "size 1.3" : "size 1.0");
}

// A single layer of splats: a 24 x 24 x 1 grid of constant density (grey,
// alpha 0.3) and a constant noise value, seen from above.
Scene layer_scene(NoiseGenerator g, float noise_value) {
  Scene s;
  s.technique = Technique::NoiseSplats;
  s.scalar = "density";
  s.colormap = "grey";
  s.range = std::make_pair(0.0f, 1.0f);
  s.opacity = {{0.0f, 0.3f}, {1.0f, 0.3f}};
  s.noise.field = "amount";
  s.noise.range = std::make_pair(0.0f, 1.0f);
  s.noise.generator = g;
  s.noise.max_amplitude = 1.0;
  s.noise.sparkle = false;
  s.width = s.height = 256;
  s.threads = 1;
  (void)noise_value;
  return s;
}

Volume layer_volume(float noise_value) {
  Volume v(Grid::regular({24, 24, 1}));
  v.add_scalar("density", std::vector<float>(24 * 24, 1.0f));
  v.add_scalar("amount", std::vector<float>(24 * 24, noise_value));
  return v;
}

TEST(NoiseSplats, WhiteNoiseKeepsTheCompositedMeanAndItsVarianceGrowsWithAmplitude) {
  // Rows 0 (no noise), 2, 4, 7 of 8: amplitudes 0, 2/7, 4/7, 1.
  std::vector<std::vector<float>> images;
  for (float value : {0.0f, 2.0f / 7, 4.0f / 7, 1.0f}) {
    const Scene s = layer_scene(NoiseGenerator::WhiteNoise, value);
    const Framebuffer fb = SceneRenderer(s, layer_volume(value)).render(0, RasterOptions{});
    images.emplace_back(fb.plane_f32(0), fb.plane_f32(0) + 256 * 256);
  }
  // Windows of 32 x 32 pixels (about 3 x 3 splats) inside the layer.
  const int lo = 48, hi = 208, w = 32;
  double prev_var = -1, worst_window = 0, worst_total = 0;
  for (size_t n = 1; n < images.size(); ++n) {
    double total_a = 0, total_b = 0, var = 0;
    for (int wy = lo; wy < hi; wy += w)
      for (int wx = lo; wx < hi; wx += w) {
        double a = 0, b = 0;
        for (int y = wy; y < wy + w; ++y)
          for (int x = wx; x < wx + w; ++x) {
            const size_t p = size_t(y) * 256 + size_t(x);
            a += images[0][p], b += images[n][p];
            var += (images[n][p] - images[0][p]) * (images[n][p] - images[0][p]);
          }
        worst_window = std::max(worst_window, std::fabs(b - a) / a);
        total_a += a, total_b += b;
      }
    worst_total = std::max(worst_total, std::fabs(total_b - total_a) / total_a);
    EXPECT_GT(var, prev_var) << "row " << n;
    prev_var = var;
  }
  std::printf("white noise: worst window mean error %.2f %%, whole layer %.2f %%\n", 100 * worst_window, 100 * worst_total);
  EXPECT_LT(worst_window, 0.03);
  EXPECT_LT(worst_total, 0.01);
}

TEST(NoiseSplats, SameBytesForThreadsTilesBatchesAndTiers) {
  for (NoiseGenerator g : {NoiseGenerator::WhiteNoise, NoiseGenerator::WeightedPoisson}) {
    Scene s = example_scene("tornado-noise");
    s.size = 20;
    s.width = s.height = 128;
    s.threads = 1;
    s.noise.generator = g;
    const DrawList dl1 = SceneRenderer(s, load_scene_volume(s)).draw_list(3);
    for (int threads : {2, 3, 8}) {
      Scene t = s;
      t.threads = threads;
      EXPECT_TRUE(SceneRenderer(t, load_scene_volume(t)).draw_list(3) == dl1) << threads << " threads";
      RasterOptions o, ref;
      o.threads = threads;
      o.tile_size = threads == 3 ? 16 : 64;
      if (threads == 8) o.batch_primitives = 5;
      ref.threads = 1;
      EXPECT_EQ(test::compare_renders(dl1, ColorFormat::Float32, ref, o, "noise-threads"), "");
    }
    EXPECT_EQ(test::compare_tiers(dl1, ColorFormat::Float32, "noise-tiers"), "");
    EXPECT_EQ(test::compare_tiers(dl1, ColorFormat::Unorm8, "noise-tiers8"), "");
  }
}

TEST(NoiseSplats, SparkleLoopsAndAFixedPatternStays) {
  Scene s = example_scene("tornado-noise");
  s.size = 16;
  s.width = s.height = 96;
  const SceneRenderer r(s, load_scene_volume(s));
  const Framebuffer f0 = r.render(0, RasterOptions{}), f1 = r.render(1, RasterOptions{}), f16 = r.render(16, RasterOptions{});
  EXPECT_TRUE(test::same_pixels(f0, f16));
  EXPECT_FALSE(test::same_pixels(f0, f1));
  s.noise.sparkle = false;
  const SceneRenderer fixed(s, load_scene_volume(s));
  EXPECT_TRUE(test::same_pixels(fixed.render(0, RasterOptions{}), fixed.render(5, RasterOptions{})));
  // The column of a splat depends on its node id, not on the order.
  EXPECT_EQ(noise_column(1, 12345, 3, 4, true, 16), noise_column(1, 12345, 19, 4, true, 16));
}

TEST(NoiseSplats, GoldenExamples) {
  const Scene s = example_scene("tornado-noise");
  const Framebuffer fb = SceneRenderer(s, load_scene_volume(s)).render(0, RasterOptions{});
  // ce6c2fb0 (was 5283781c): a dot's x and y are drawn in one order on
  // every machine (tests/arch_test.sh found them swapped between x86-64
  // and aarch64: a call's argument order is unspecified).
  EXPECT_EQ(hex64(hash_framebuffer(fb)), "ce6c2fb0434a687d");
  Scene icons = s;  // 8.4: one vector field and two scalars in one picture
  icons.noise.icons = true;
  icons.noise.color_by = "height";
  icons.size = 16;
  const Framebuffer fi = SceneRenderer(icons, load_scene_volume(icons)).render(0, RasterOptions{});
  EXPECT_EQ(hex64(hash_framebuffer(fi)), "09dceaa6cdbdf65c");  // was d2f6dde2, as above
}

std::string error_of(const Scene& s) {
  try {
    SceneRenderer(s, load_scene_volume(s));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(NoiseSplats, BadInputNamesTheKey) {
  Scene s = example_scene("tornado-noise");
  s.size = 8;
  s.noise.field = "salinity";
  EXPECT_NE(error_of(s).find("noise.field: "), std::string::npos) << error_of(s);
  s.noise.field.clear();
  EXPECT_NE(error_of(s).find("noise.field: missing"), std::string::npos) << error_of(s);
  s.noise.field = "magnitude";
  s.noise.max_dots = 5000;
  EXPECT_NE(error_of(s).find("noise.max_dots: the texture is too small"), std::string::npos) << error_of(s);
  const std::string head = R"({"technique": "noise-splats", "noise": )";
  EXPECT_NE(test::scene_parse_error(head + R"({"rows": 0}})").find("scene.noise.rows"), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"columns": 0}})").find("scene.noise.columns"), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"max_amplitude": 1.5}})").find("scene.noise.max_amplitude"), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"max_amplitude": -0.1}})").find("scene.noise.max_amplitude"), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"generator": "poison"}})").find("did you mean \"poisson\""), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"granularity": 20}})").find("scene.noise.granularity"), std::string::npos);
  EXPECT_EQ(test::scene_parse_error(head + R"({"field": "velocity_x", "generator": "dither-increment", "rows": 4}})"), "");
}

}  // namespace
