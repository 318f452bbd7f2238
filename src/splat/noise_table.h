// Noise Splats' texture table (thesis 8.2, 8.3): rows of increasing noise
// (white-noise amplitude, or dot count) by independent columns, each a
// LUMINANCE_ALPHA texture over the splat's extent whose alpha is the
// footprint F / F(0). White noise: L = 1, alpha = F/F(0) (1 + w z) / (1 + W)
// with z uniform in [-1, 1) per noise cell, w the row's amplitude and W the
// largest (so no texel exceeds 1 and every row keeps the noise-free mean;
// the splat's alpha is multiplied by 1 + W to match). Dots: L is the dots'
// coverage (discs `granularity` texels wide), alpha = F / F(0).
#pragma once

#include <memory>
#include <vector>

#include "raster/texture.h"
#include "scene/technique_params.h"
#include "splat/kernels.h"
#include "splat/noise_patterns.h"

namespace refsplat {

struct NoiseTableSpec {
  NoiseGenerator generator = NoiseGenerator::Stretched;
  int rows = 8, columns = 4;
  double max_amplitude = 0.8;
  int max_dots = 40;
  double granularity = 2.0;  // texels
  int resolution = 64;
  double extent = kCrawfisMaxSupport;  // the texture spans [-extent, extent]^2 grid units
  uint64_t seed = 1;
  int threads = 0;  // worker threads making the table (0 = all cores); the table does not depend on it
};

// The spec taken from a scene's noise parameters (texture size, extent).
NoiseTableSpec noise_table_spec(const NoiseParams& p, double extent);

// Throws std::invalid_argument("noise.<key>: ...") for rows or columns < 1,
// an amplitude outside [0, 1], or more dots than the texture holds: dots
// covering more than 30 % of the footprint's disc.
void check_noise_table_spec(const NoiseTableSpec& spec, double support);

// Discs of `diameter` texels at the dots, painted into an n x n intensity
// image spanning [-extent, extent]^2 (coverage by 4 x 4 samples per texel;
// overlapping dots take the larger coverage).
void paint_dots(std::vector<float>& intensity, int n, double extent, const std::vector<Dot>& dots, double diameter);

class NoiseTable {
 public:
  NoiseTable(const Kernel& kernel, const NoiseTableSpec& spec);
  const NoiseTableSpec& spec() const { return spec_; }
  bool has_dots() const { return spec_.generator != NoiseGenerator::WhiteNoise; }
  // The white-noise amplitude, or the dots asked for, of a row.
  double amplitude(int row) const;
  int expected_dots(int row) const;
  // The factor the splat's alpha takes (1 + max amplitude for white noise).
  float alpha_scale() const;

  const std::shared_ptr<const Texture>& shared_texture(int row, int column) const;
  const Texture& texture(int row, int column) const { return *shared_texture(row, column); }
  const std::vector<Dot>& dots(int row, int column) const;
  // The float channels before quantisation (row-major, n x n), for tests.
  const std::vector<float>& intensity(int row, int column) const;
  const std::vector<float>& opacity(int row, int column) const;

 private:
  size_t at(int row, int column) const;
  NoiseTableSpec spec_;
  std::vector<std::shared_ptr<const Texture>> textures_;
  std::vector<std::vector<Dot>> dots_;
  std::vector<std::vector<float>> intensity_, opacity_;
};

}  // namespace refsplat
