#include "splat/vector_icons.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "splat/splat_rng.h"
#include "util/memory_limit.h"
#include "util/pinned_math.h"

namespace refsplat {

namespace {

// One icon at relative position (du, dv) from its head, texture units:
// a Gaussian head and a tail behind it (towards -u) that narrows and fades.
double icon(double du, double dv, double head, double length) {
  const double h = pm::expd(-(du * du + dv * dv) / (2 * head * head));
  double t = 0;
  if (du < 0 && du > -length) {
    const double s = -du / length;  // 0 at the head, 1 at the tail's end
    const double w = head * (1 - 0.8 * s);
    t = (1 - s) * pm::expd(-dv * dv / (2 * w * w));
  }
  return std::max(h, t);
}

double smooth_window(double v, double band) {
  const double d = std::min(v, 1 - v) / band;
  if (d >= 1) return 1;
  if (d <= 0) return 0;
  return d * d * (3 - 2 * d);
}

}  // namespace

IconTable::IconTable(const Kernel& kernel, const IconTableParams& spec, IconTextureKind kind) : spec_(spec) {
  const int n = spec.resolution, rows = spec.foreshortening, phases = spec.phases;
  if (n < 4 || n > 1024) throw std::invalid_argument("icon texture size must be in 4..1024");
  if (rows < 1 || rows > 256 || phases < 1 || phases > 256) throw std::invalid_argument("icon table needs 1..256 rows and phases");
  if (n % phases != 0) throw std::invalid_argument("icon texture size must be a multiple of the phase count");
  if (!(spec.extent > 0.1) || !(spec.max_length >= spec.min_length) || spec.min_length < 0)
    throw std::invalid_argument("bad icon table parameters");
  // About 32 bytes a texel with the samplers' float copies: refuse a table
  // over the memory limit before it is made (1024^2 x 256 x 256 is 2 TiB).
  check_memory(32.0 * n * n * rows * phases, "an icon table of " + std::to_string(rows) + " x " + std::to_string(phases) +
                                                 " textures of " + std::to_string(n) + "^2 texels");
  // The footprint on the texel grid.
  footprint_.resize(size_t(n) * n);
  const double peak = kernel.footprint(0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = ((i + 0.5) / n * 2 - 1) * spec.extent, y = ((j + 0.5) / n * 2 - 1) * spec.extent;
      footprint_[size_t(j) * n + i] = float(kernel.footprint(std::sqrt(x * x + y * y)) / peak);
    }
  // Icon heads, the same for every row and phase.
  SplatRng rng(spec.seed, 0, RngPurpose::IconPhase);
  std::vector<std::pair<double, double>> heads(size_t(spec.icons));
  for (auto& h : heads) h = {rng.uniform(), spec.window + (1 - 2 * spec.window) * rng.uniform()};
  textures_.resize(size_t(rows) * phases);
  intensity_.resize(textures_.size());
  opacity_.resize(textures_.size());
  const int shift = n / phases;  // texels per phase
  for (int r = 0; r < rows; ++r) {
    const double length = rows == 1 ? spec.max_length
                                    : spec.min_length + (spec.max_length - spec.min_length) * r / double(rows - 1);
    std::vector<float> base(size_t(n) * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double u = (i + 0.5) / n, v = (j + 0.5) / n;
        double val = 0;
        for (const auto& [hu, hv] : heads) {
          double du = u - hu;
          du -= std::floor(du + 0.5);  // wrapped around u: the cylinder
          val = std::max(val, icon(du, v - hv, spec.head_radius, length));
        }
        base[size_t(j) * n + i] = float(std::min(1.0, val) * smooth_window(v, spec.window));
      }
    for (int p = 0; p < phases; ++p) {
      // Phase p: the base image shifted by p * shift texels along +u (exactly
      // cyclic, so phase `phases` is phase 0).
      std::vector<float> I(size_t(n) * n), A(size_t(n) * n);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const int src = ((i - p * shift) % n + n) % n;
          I[size_t(j) * n + i] = base[size_t(j) * n + src];
        }
      for (size_t t = 0; t < I.size(); ++t)
        A[t] = kind == IconTextureKind::IconsAndFootprint ? std::max(I[t], footprint_[t]) : I[t];
      std::vector<float> la(2 * I.size());
      for (size_t t = 0; t < I.size(); ++t) {
        la[2 * t] = I[t];
        la[2 * t + 1] = A[t];
      }
      const size_t idx = size_t(r) * phases + p;
      if (spec.type == TexelType::F32) {
        textures_[idx] = std::make_shared<const Texture>(Texture::from_f32(TexFormat::LuminanceAlpha, n, n, la));
      } else {
        std::vector<uint8_t> b(la.size());
        for (size_t t = 0; t < la.size(); ++t) b[t] = uint8_t(std::lround(la[t] * 255.0));
        textures_[idx] = std::make_shared<const Texture>(Texture::from_u8(TexFormat::LuminanceAlpha, n, n, std::move(b)));
      }
      intensity_[idx] = std::move(I);
      opacity_[idx] = std::move(A);
    }
  }
}

const std::shared_ptr<const Texture>& IconTable::shared_texture(int row, int phase) const {
  const int phases = spec_.phases;
  row = std::clamp(row, 0, spec_.foreshortening - 1);
  phase = ((phase % phases) + phases) % phases;
  return textures_[size_t(row) * phases + size_t(phase)];
}

const std::vector<float>& IconTable::intensity(int row, int phase) const {
  const int phases = spec_.phases;
  phase = ((phase % phases) + phases) % phases;
  return intensity_[size_t(std::clamp(row, 0, spec_.foreshortening - 1)) * phases + size_t(phase)];
}

const std::vector<float>& IconTable::opacity(int row, int phase) const {
  const int phases = spec_.phases;
  phase = ((phase % phases) + phases) % phases;
  return opacity_[size_t(std::clamp(row, 0, spec_.foreshortening - 1)) * phases + size_t(phase)];
}

}  // namespace refsplat
