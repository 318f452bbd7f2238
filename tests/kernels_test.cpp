// Reconstruction kernels and footprints against DESIGN.md's values, numeric
// integration, and the lattice ripple.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scene/names.h"
#include "splat/kernels.h"

using namespace refsplat;

namespace {

double simpson(double (*f)(double, double), double arg, double a, double b, int n = 4000) {
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = a + (b - a) * i / n;
    s += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * f(x, arg);
  }
  return s * (b - a) / (3 * n);
}

TEST(Kernels, CrawfisMaxValues) {
  EXPECT_NEAR(crawfis_max::h(0.0), 0.557527, 1e-6);
  EXPECT_NEAR(crawfis_max::h(0.5), 0.351970, 1e-6);
  EXPECT_NEAR(crawfis_max::h(1.0), 0.069526, 1e-6);
  EXPECT_EQ(crawfis_max::h(1.6), 0.0);
  // Continuous at the knots s and t.
  EXPECT_NEAR(crawfis_max::h(crawfis_max::s - 1e-9), crawfis_max::h(crawfis_max::s + 1e-9), 1e-6);
  EXPECT_NEAR(crawfis_max::h(crawfis_max::t - 1e-9), 0.0, 1e-6);
  EXPECT_NEAR(crawfis_max::footprint(0.0), 0.699944, 1e-6);
  EXPECT_NEAR(crawfis_max::footprint(0.5), 0.427744, 1e-6);
  EXPECT_NEAR(crawfis_max::footprint(1.0), 0.073868, 1e-6);
  EXPECT_NEAR(crawfis_max::footprint(1.5), 1.129e-4, 1e-7);
  EXPECT_EQ(crawfis_max::footprint(1.6), 0.0);
}

TEST(Kernels, ClosedFormFootprintMatchesNumericIntegration) {
  double worst = 0;
  for (double r = 0; r < 1.556; r += 0.0137) {
    const double zmax = std::sqrt(crawfis_max::t * crawfis_max::t - r * r);
    const double numeric =
        2 * simpson([](double z, double rr) { return crawfis_max::h(std::sqrt(rr * rr + z * z)); }, r, 0, zmax);
    worst = std::max(worst, std::fabs(numeric - crawfis_max::footprint(r)));
  }
  EXPECT_LT(worst, 1e-7);
}

TEST(Kernels, FootprintsIntegrateToOne) {
  // The closed form itself, without normalisation.
  const double total = simpson([](double r, double) { return 2 * M_PI * r * crawfis_max::footprint(r); }, 0, 0,
                               crawfis_max::t, 20000);
  EXPECT_NEAR(total, 1.0, 1e-4);
  std::printf("[ Crawfis-Max footprint integral: %.7f ]\n", total);
  for (KernelKind k : {KernelKind::CrawfisMax, KernelKind::Gaussian, KernelKind::MaxQuadratic})
    EXPECT_NEAR(footprint_integral(Kernel(k)), 1.0, 1e-6) << to_string(k);
}

// The 2D lattice sum of footprints: how flat one layer of unit density splats.
void lattice_ripple(const Kernel& k, double& lo, double& hi) {
  lo = 1e9;
  hi = -1e9;
  for (int a = 0; a <= 20; ++a)
    for (int b = 0; b <= 20; ++b) {
      const double x = a / 20.0, y = b / 20.0;
      double s = 0;
      for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j) s += k.footprint(std::hypot(x - i, y - j));
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
}

TEST(Kernels, LatticeRipple) {
  double lo, hi, glo, ghi;
  lattice_ripple(Kernel(KernelKind::CrawfisMax), lo, hi);
  lattice_ripple(Kernel(KernelKind::Gaussian), glo, ghi);
  std::printf("[ 2D lattice sum: Crawfis-Max [%.5f, %.5f], Gaussian (sigma 0.55, same support) [%.5f, %.5f] ]\n", lo, hi,
              glo, ghi);
  EXPECT_GT(lo, 0.9984);  // "about [0.9985, 1.0025]"
  EXPECT_LT(hi, 1.0026);
  EXPECT_GT(ghi - glo, 2 * (hi - lo));  // the truncated Gaussian ripples measurably more
}

TEST(Kernels, Names) {
  EXPECT_EQ(kernel_from_string("gaussian"), KernelKind::Gaussian);
  EXPECT_THROW(kernel_from_string("box"), std::invalid_argument);
}

}  // namespace
