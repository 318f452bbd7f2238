#include "splat/noise_table.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "util/pinned_math.h"
#include "util/memory_limit.h"
#include "util/threads.h"

namespace refsplat {

NoiseTableSpec noise_table_spec(const NoiseParams& p, double extent) {
  NoiseTableSpec s;
  s.generator = p.generator;
  s.rows = p.rows;
  s.columns = p.columns;
  s.max_amplitude = p.max_amplitude;
  s.max_dots = p.max_dots;
  s.granularity = p.granularity;
  s.resolution = p.texture_size;
  s.extent = extent;
  s.seed = p.seed;
  return s;
}

void check_noise_table_spec(const NoiseTableSpec& s, double support) {
  auto fail = [](const std::string& key, const std::string& why) { throw std::invalid_argument("noise." + key + ": " + why); };
  if (s.rows < 1 || s.rows > 256) fail("rows", "must be in 1..256, got " + std::to_string(s.rows));
  if (s.columns < 1 || s.columns > 64) fail("columns", "must be in 1..64, got " + std::to_string(s.columns));
  if (!(s.max_amplitude >= 0 && s.max_amplitude <= 1)) fail("max_amplitude", "must be in [0, 1]");
  if (s.resolution < 4 || s.resolution > 1024) fail("texture_size", "must be in 4..1024");
  if (!(s.granularity >= 0.5 && s.granularity <= s.resolution / 4.0))
    fail("granularity", "must be in [0.5, texture_size / 4] texels");
  if (s.max_dots < 0 || s.max_dots > 100000) fail("max_dots", "must be in 0..100000");
  if (s.generator != NoiseGenerator::WhiteNoise) {
    // The dots' area against the footprint's disc, in texels.
    const double texel = 2 * s.extent / s.resolution;
    const double disc = pm::kPi * (support / texel) * (support / texel);
    const double dots = s.max_dots * pm::kPi * 0.25 * s.granularity * s.granularity;
    if (dots > 0.3 * disc)
      fail("max_dots", "the texture is too small for " + std::to_string(s.max_dots) + " dots of " +
                           std::to_string(s.granularity) + " texels: they would cover " +
                           std::to_string(int(std::lround(100 * dots / disc))) +
                           " % of the footprint (at most 30 %); fewer dots, smaller ones or a larger noise.texture_size");
  }
}

void paint_dots(std::vector<float>& v, int n, double extent, const std::vector<Dot>& dots, double diameter) {
  const double texel = 2 * extent / n, radius = 0.5 * diameter * texel;
  for (const Dot& d : dots) {
    // The texels the disc can touch.
    const int i0 = std::max(0, int(std::floor((d.position.x - radius + extent) / texel)));
    const int i1 = std::min(n - 1, int(std::floor((d.position.x + radius + extent) / texel)));
    const int j0 = std::max(0, int(std::floor((d.position.y - radius + extent) / texel)));
    const int j1 = std::min(n - 1, int(std::floor((d.position.y + radius + extent) / texel)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        int in = 0;
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx) {
            const double x = -extent + (i + (sx + 0.5) / 4) * texel - d.position.x;
            const double y = -extent + (j + (sy + 0.5) / 4) * texel - d.position.y;
            in += x * x + y * y < radius * radius;
          }
        float& t = v[size_t(j) * size_t(n) + size_t(i)];
        t = std::max(t, float(in) / 16.0f);
      }
  }
}

namespace {

std::vector<Dot> generate_dots(const Kernel& k, const NoiseTableSpec& s, int row, int column, int count) {
  const double R = k.support(), peak = k.footprint(0);
  const RadialWeight weight = [&](double r) { return r < R ? k.footprint(r) / peak : 0.0; };
  // One stream per column (the progressive generators: rows are prefixes
  // of one sequence), or per cell of the table (dithering).
  const bool progressive = s.generator != NoiseGenerator::DitherThreshold && s.generator != NoiseGenerator::DitherIncrement;
  SplatRng rng(s.seed, uint64_t(column) * 65536 + (progressive ? 0 : uint64_t(row) + 1), RngPurpose::NoiseTable);
  switch (s.generator) {
    case NoiseGenerator::WhiteNoise:
      return {};
    case NoiseGenerator::RandomDots:
      return random_dots(rng, count, R);
    case NoiseGenerator::Poisson:
      return poisson_dots(rng, count, R, nullptr);
    case NoiseGenerator::WeightedPoisson:
      return poisson_dots(rng, count, R, &weight);
    case NoiseGenerator::DitherThreshold:
      return dither_dots(rng, count, R, weight, DitherWeighting::ThresholdByWeight);
    case NoiseGenerator::DitherIncrement:
      return dither_dots(rng, count, R, weight, DitherWeighting::IncrementByWeight);
    case NoiseGenerator::Stretched: {
      if (k.kind() == KernelKind::Gaussian) {
        const double sigma = k.sigma();
        return stretched_dots(rng, count, [&](double rho) { return gaussian_stretch_radius(rho, sigma, R); });
      }
      const RadialStretch stretch(weight, R);
      return stretched_dots(rng, count, [&](double rho) { return stretch.radius(rho); });
    }
  }
  return {};
}

}  // namespace

NoiseTable::NoiseTable(const Kernel& k, const NoiseTableSpec& s) : spec_(s) {
  check_noise_table_spec(s, k.support());
  check_memory(32.0 * s.resolution * s.resolution * s.rows * s.columns,
               "a noise table of " + std::to_string(s.rows) + " x " + std::to_string(s.columns) + " textures of " +
                   std::to_string(s.resolution) + "^2 texels");
  const size_t cells = size_t(s.rows) * size_t(s.columns);
  textures_.resize(cells);
  dots_.resize(cells);
  intensity_.resize(cells);
  opacity_.resize(cells);
  const int n = s.resolution;
  std::vector<float> foot(size_t(n) * size_t(n));
  const double peak = k.footprint(0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = ((i + 0.5) / n * 2 - 1) * s.extent, y = ((j + 0.5) / n * 2 - 1) * s.extent;
      foot[size_t(j) * size_t(n) + size_t(i)] = float(k.footprint(std::sqrt(x * x + y * y)) / peak);
    }
  tbb::task_arena arena(resolve_threads(s.threads));
  arena.execute([&] { tbb::parallel_for(0, s.columns, [&](int c) {
    // The progressive generators make the last row's dots once; rows take prefixes.
    std::vector<Dot> all;
    if (has_dots() && s.generator != NoiseGenerator::DitherThreshold && s.generator != NoiseGenerator::DitherIncrement)
      all = generate_dots(k, s, s.rows - 1, c, s.max_dots);
    SplatRng noise(s.seed, uint64_t(c) * 65536 + 40000, RngPurpose::NoiseTable);
    const int g = std::max(1, int(std::lround(s.granularity)));
    const int cellsx = (n + g - 1) / g;
    std::vector<float> z(size_t(cellsx) * size_t(cellsx));
    for (float& v : z) v = noise.symmetric();  // one noise field per column: rows differ in amplitude only
    for (int r = 0; r < s.rows; ++r) {
      const size_t at_rc = at(r, c);
      std::vector<float>& L = intensity_[at_rc];
      std::vector<float>& A = opacity_[at_rc];
      A = foot;
      if (has_dots()) {
        L.assign(foot.size(), 0.0f);
        const int want = expected_dots(r);
        dots_[at_rc] = all.empty() ? generate_dots(k, s, r, c, want)
                                   : std::vector<Dot>(all.begin(), all.begin() + std::min<size_t>(all.size(), size_t(want)));
        paint_dots(L, n, s.extent, dots_[at_rc], s.granularity);
      } else {
        L.assign(foot.size(), 1.0f);
        const float w = float(amplitude(r)), scale = 1.0f / (1.0f + float(s.max_amplitude));
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const size_t t = size_t(j) * size_t(n) + size_t(i);
            A[t] = foot[t] * (1.0f + w * z[size_t(j / g) * size_t(cellsx) + size_t(i / g)]) * scale;
          }
      }
      std::vector<uint8_t> b(foot.size() * 2);
      for (size_t t = 0; t < foot.size(); ++t) {
        b[2 * t] = uint8_t(std::lround(std::clamp(L[t], 0.0f, 1.0f) * 255.0f));
        b[2 * t + 1] = uint8_t(std::lround(std::clamp(A[t], 0.0f, 1.0f) * 255.0f));
      }
      textures_[at_rc] = std::make_shared<const Texture>(Texture::from_u8(TexFormat::LuminanceAlpha, n, n, std::move(b)));
    }
  }); });
}

size_t NoiseTable::at(int row, int column) const {
  if (row < 0 || row >= spec_.rows || column < 0 || column >= spec_.columns)
    throw std::out_of_range("noise table: no texture (" + std::to_string(row) + ", " + std::to_string(column) + ")");
  return size_t(row) * size_t(spec_.columns) + size_t(column);
}

double NoiseTable::amplitude(int row) const {
  return spec_.rows == 1 ? spec_.max_amplitude : spec_.max_amplitude * row / (spec_.rows - 1);
}

int NoiseTable::expected_dots(int row) const {
  return spec_.rows == 1 ? spec_.max_dots : int(std::lround(double(spec_.max_dots) * row / (spec_.rows - 1)));
}

float NoiseTable::alpha_scale() const { return has_dots() ? 1.0f : 1.0f + float(spec_.max_amplitude); }

const std::shared_ptr<const Texture>& NoiseTable::shared_texture(int row, int column) const { return textures_[at(row, column)]; }
const std::vector<Dot>& NoiseTable::dots(int row, int column) const { return dots_[at(row, column)]; }
const std::vector<float>& NoiseTable::intensity(int row, int column) const { return intensity_[at(row, column)]; }
const std::vector<float>& NoiseTable::opacity(int row, int column) const { return opacity_[at(row, column)]; }

}  // namespace refsplat
