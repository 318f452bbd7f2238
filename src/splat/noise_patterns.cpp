#include "splat/noise_patterns.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "util/pinned_math.h"

namespace refsplat {

namespace {

// A uniform point of the disc of radius R (rejection from the square).
glm::dvec2 in_disc(SplatRng& rng, double R) {
  for (;;) {
    // Two statements: the order in which a call's arguments are evaluated is
    // unspecified (GCC takes them right to left on x86-64, left to right on
    // aarch64), so one draw per statement keeps x first on every machine.
    const double x = rng.symmetric();
    const double y = rng.symmetric();
    const glm::dvec2 p(x, y);
    if (p.x * p.x + p.y * p.y < 1.0) return R * p;
  }
}

}  // namespace

std::vector<Dot> random_dots(SplatRng& rng, int n, double R) {
  std::vector<Dot> out;
  for (int k = 0; k < n; ++k) out.push_back({in_disc(rng, R), 0.0});
  return out;
}

std::vector<Dot> poisson_dots(SplatRng& rng, int n, double R, const RadialWeight* weight) {
  std::vector<Dot> out;
  double d = 2 * R;  // no second dot fits at first: the pattern starts wide
  int fails = 0;
  while (int(out.size()) < n) {
    const glm::dvec2 x = in_disc(rng, R);
    const double w = weight ? (*weight)(glm::length(x)) : 1.0;
    bool ok = w > 0;
    const double spacing = ok ? d / std::sqrt(w) : 0.0;
    for (size_t i = 0; ok && i < out.size(); ++i) {
      const glm::dvec2 e = x - out[i].position;
      ok = e.x * e.x + e.y * e.y >= spacing * spacing;
    }
    if (ok) {
      out.push_back({x, spacing});
      fails = 0;
    } else if (++fails >= 64) {
      d *= 0.9;
      fails = 0;
    }
  }
  return out;
}

std::vector<Dot> dither_dots(SplatRng& rng, int wanted, double R, const RadialWeight& weight, DitherWeighting mode) {
  std::vector<Dot> out;
  if (wanted <= 0) return out;
  // 16 cells per wanted dot; when the increment is weighted, as many more as
  // the weight's mean over the square takes away.
  double cells = 16.0 * wanted;
  if (mode == DitherWeighting::IncrementByWeight) {
    double sum = 0;
    const int m = 256;
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const double x = -R + (i + 0.5) * 2 * R / m, y = -R + (j + 0.5) * 2 * R / m;
        sum += weight(std::sqrt(x * x + y * y));
      }
    cells /= std::max(sum / (m * m), 1e-6);
  }
  const int m = std::max(1, int(std::lround(std::sqrt(cells))));
  const double cs = 2 * R / m;
  // Potentials of the row above and the current row, with a zero border.
  std::vector<double> up(size_t(m) + 2, 0.0), cur(size_t(m) + 2, 0.0);
  for (int j = 0; j < m; ++j) {
    std::fill(cur.begin(), cur.end(), 0.0);
    for (int i = 0; i < m; ++i) {
      const glm::dvec2 c(-R + (i + 0.5) * cs, R - (j + 0.5) * cs);  // top to bottom
      const double r = glm::length(c);
      const double w = r < R ? weight(r) : 0.0;
      double inc = 1.0 / 16 + rng.symmetric() / 64.0;  // U(1/16 - 1/64, 1/16 + 1/64)
      if (mode == DitherWeighting::IncrementByWeight) inc *= w;
      const size_t x = size_t(i) + 1;
      double t = (4 * cur[x - 1] + up[x - 1] + 2 * up[x] + up[x + 1]) / 8 + inc;
      const double jx = rng.symmetric(), jy = rng.symmetric();  // drawn for every cell: a fixed stream
      const bool can = mode == DitherWeighting::ThresholdByWeight ? w > 0 && t >= 0.5 / w : r < R && t >= 0.5;
      if (can) {
        out.push_back({c + 0.5 * cs * glm::dvec2(jx, jy), 0.0});
        t -= 1;
      }
      cur[x] = t;
    }
    std::swap(up, cur);
  }
  return out;
}

RadialStretch::RadialStretch(const RadialWeight& weight, double R, int samples) : R_(R), cumulative_(size_t(samples) + 1, 0.0) {
  if (!(R > 0) || samples < 2) throw std::invalid_argument("a radial stretch needs R > 0 and 2 or more samples");
  // The running integral of w(s) s ds by the trapezoid rule.
  double prev = 0;
  for (int i = 1; i <= samples; ++i) {
    const double r0 = R * (i - 1) / samples, r1 = R * i / samples;
    const double f1 = weight(r1) * r1;
    cumulative_[size_t(i)] = cumulative_[size_t(i) - 1] + 0.5 * (prev + f1) * (r1 - r0);
    prev = f1;
  }
  const double total = cumulative_.back();
  if (!(total > 0)) throw std::invalid_argument("a radial stretch needs a weight with some mass");
  for (double& c : cumulative_) c /= total;
}

double RadialStretch::radius(double rho) const {
  const double target = std::clamp(rho * rho, 0.0, 1.0);
  const auto it = std::lower_bound(cumulative_.begin() + 1, cumulative_.end(), target);
  const size_t i = size_t(std::min(it, cumulative_.end() - 1) - cumulative_.begin());
  const double c0 = cumulative_[i - 1], c1 = cumulative_[i];
  const double f = c1 > c0 ? (target - c0) / (c1 - c0) : 0.0;
  const double n = double(cumulative_.size() - 1);
  return R_ * (double(i - 1) + std::clamp(f, 0.0, 1.0)) / n;
}

double gaussian_stretch_radius(double rho, double sigma, double R) {
  const double mass = 1 - pm::expd(-R * R / (2 * sigma * sigma));
  const double a = 1 - std::clamp(rho * rho, 0.0, 1.0) * mass;
  return sigma * std::sqrt(std::max(0.0, -2 * pm::logd(a)));
}

std::vector<Dot> stretched_dots(SplatRng& rng, int n, const std::function<double(double)>& radius) {
  std::vector<Dot> out;
  for (int k = 0; k < n; ++k) {
    const glm::dvec2 q = in_disc(rng, 1.0);
    const double rho = glm::length(q);
    out.push_back({rho > 0 ? q * (radius(rho) / rho) : q, 0.0});
  }
  return out;
}

}  // namespace refsplat
