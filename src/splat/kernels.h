// Reconstruction kernels and their footprints (thesis 3.6, 6.1; DESIGN.md).
//
// A 3D kernel h(R) reconstructs a scalar field from its samples on a unit
// lattice; its footprint F(r) is h integrated along a viewing ray at
// distance r from the sample. Every footprint here integrates to 1 over the
// plane, so a layer of unit density splats to about 1 and a column of
// constant density to about its length (in grid units).
#pragma once

#include "scene/technique_params.h"

namespace refsplat {



// Crawfis-Max constants (DESIGN.md).
namespace crawfis_max {
constexpr double s = 0.8893919243498159, t = 1.556227804798694;
constexpr double a = 0.5575267703530060, b = -1.157744128784905, c = 0.6710333014812285;
constexpr double d = 0.067598983313541278, e = 0.2824741750452964;
double h(double R);
// The footprint in closed form (piecewise polynomials and log terms).
double footprint(double r);
}  // namespace crawfis_max
static_assert(crawfis_max::t == kCrawfisMaxSupport);

class Kernel {
 public:
  explicit Kernel(KernelKind kind, double gaussian_sigma = 0.55);
  KernelKind kind() const { return kind_; }
  // Radius beyond which the footprint is zero, in grid units.
  double support() const { return support_; }
  // The 3D kernel (for MaxQuadratic, the 2D filter), normalised.
  double h(double R) const;
  // The footprint, normalised to integrate to 1 over the plane.
  double footprint(double r) const;
  // The Gaussian's standard deviation, grid units.
  double sigma() const { return sigma_; }

 private:
  double raw_footprint(double r) const;
  KernelKind kind_;
  double sigma_;  // Gaussian only
  double support_;
  double scale_ = 1.0;  // normalisation of the footprint
};

// Numeric integral of 2 pi r F(r) dr over [0, support] (composite Simpson).
double footprint_integral(const Kernel& k, int steps = 20000);

}  // namespace refsplat
