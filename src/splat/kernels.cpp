#include "splat/kernels.h"

#include <cmath>
#include <stdexcept>

#include "util/pinned_math.h"

namespace refsplat {

namespace crawfis_max {

double h(double R) {
  if (R < 0) R = -R;
  if (R < s) return a + b * R * R + c * R * R * R;
  if (R < t) {
    const double u = t - R;
    return u * u * (d + e * u);
  }
  return 0;
}

namespace {

// The integral over [0, z] of A0 + A1 R + A2 R^2 + A3 R^3 with R = sqrt(r^2 + z^2):
// A0 z + A1 (z R + r^2 ln((z + R) / r)) / 2 + A2 (r^2 z + z^3 / 3)
//      + A3 (z R^3 / 4 + 3 r^2 z R / 8 + 3 r^4 ln((z + R) / r) / 8).
double poly_integral(const double A[4], double r, double z) {
  const double R = std::sqrt(r * r + z * z);
  const double lg = r > 0 ? pm::logd((z + R) / r) : 0.0;  // r^2 ln(...) -> 0 as r -> 0
  return A[0] * z + A[1] * 0.5 * (z * R + r * r * lg) + A[2] * (r * r * z + z * z * z / 3) +
         A[3] * (z * R * R * R / 4 + 3 * r * r * z * R / 8 + 3 * r * r * r * r * lg / 8);
}

}  // namespace

double footprint(double r) {
  if (r < 0) r = -r;
  if (r >= t) return 0;
  // Inner piece a + b R^2 + c R^3; outer piece (t - R)^2 (d + e (t - R))
  // expanded in powers of R.
  const double inner[4] = {a, 0, b, c};
  const double outer[4] = {d * t * t + e * t * t * t, -2 * d * t - 3 * e * t * t, d + 3 * e * t, -e};
  const double z2 = std::sqrt(t * t - r * r);
  double F;
  if (r < s) {
    const double z1 = std::sqrt(s * s - r * r);
    F = poly_integral(inner, r, z1) + poly_integral(outer, r, z2) - poly_integral(outer, r, z1);
  } else {
    F = poly_integral(outer, r, z2);
  }
  return 2 * F;
}

}  // namespace crawfis_max

Kernel::Kernel(KernelKind kind, double sigma) : kind_(kind), sigma_(sigma) {
  if (!(sigma > 0.05 && sigma < 5)) throw std::invalid_argument("Gaussian sigma must be in (0.05, 5) grid units");
  switch (kind) {
    case KernelKind::CrawfisMax:
    case KernelKind::Gaussian:
      support_ = crawfis_max::t;
      break;
    case KernelKind::MaxQuadratic:
      support_ = 1.3778;
      break;
  }
  scale_ = 1.0;
  scale_ = 1.0 / footprint_integral(*this);
}

double Kernel::h(double R) const {
  R = std::fabs(R);
  switch (kind_) {
    case KernelKind::CrawfisMax:
      return crawfis_max::h(R);
    case KernelKind::Gaussian:
      return R < support_ ? pm::expd(-R * R / (2 * sigma_ * sigma_)) : 0.0;
    case KernelKind::MaxQuadratic: {
      constexpr double s = 0.4848, t = 1.3778;
      if (R <= s) return 1 - R * R / (s * t);
      if (R <= t) return (t - R) * (t - R) / (t * (t - s));
      return 0;
    }
  }
  return 0;
}

double Kernel::raw_footprint(double r) const {
  r = std::fabs(r);
  if (r >= support_) return 0;
  switch (kind_) {
    case KernelKind::CrawfisMax:
      return crawfis_max::footprint(r);
    case KernelKind::MaxQuadratic:
      return h(r);
    case KernelKind::Gaussian: {
      // Simpson along the ray through the truncated kernel.
      const double zmax = std::sqrt(support_ * support_ - r * r);
      const int n = 400;
      double sum = 0;
      for (int i = 0; i <= n; ++i) {
        const double z = zmax * i / n;
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * h(std::sqrt(r * r + z * z));
      }
      return 2 * sum * zmax / (3 * n);
    }
  }
  return 0;
}

double Kernel::footprint(double r) const { return scale_ * raw_footprint(r); }

double footprint_integral(const Kernel& k, int steps) {
  if (steps % 2) ++steps;
  const double R = k.support();
  double sum = 0;
  for (int i = 0; i <= steps; ++i) {
    const double r = R * i / steps;
    const double w = (i == 0 || i == steps) ? 1 : (i % 2 ? 4 : 2);
    sum += w * 2 * pm::kPi * r * k.footprint(r);
  }
  return sum * R / (3 * steps);
}

}  // namespace refsplat
