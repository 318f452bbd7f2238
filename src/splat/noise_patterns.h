// The point distributions of Noise Splats (thesis 8.2.2-8.2.5): where the
// dots of one noise texture go. Positions are in grid units around the
// splat's centre, inside the disc of the footprint's support R. A weight w(r)
// (the footprint over its peak, F(r) / F(0)) makes the weighted generators'
// density follow the reconstruction function, so that overlapping splats sum
// to an even density (8.2.3).
#pragma once

#include <functional>
#include <vector>

#include <glm/vec2.hpp>

#include "splat/splat_rng.h"

namespace refsplat {

// w(r) for r >= 0; 0 at and beyond the support.
using RadialWeight = std::function<double(double)>;

struct Dot {
  glm::dvec2 position;
  double spacing = 0;  // Poisson: the distance this dot kept from every earlier one
};

// n dots uniform in the disc of radius R (8.2.2). The first k of n are the
// k-dot pattern: rows of a table are prefixes of one sequence.
std::vector<Dot> random_dots(SplatRng& rng, int n, double R);

// A progressive Poisson disc sequence (8.2.3): each dot keeps a distance of
// at least d from every earlier one, d starting wide and shrinking by 10 %
// after 64 candidates in a row fail. With a weight the distance is
// d / sqrt(w(|x|)) at the candidate x, so that the density of a saturated
// pattern, which goes as 1 / distance^2, follows w. (The thesis makes the
// threshold inversely proportional to h, which gives a density following
// h^2; its aim is a density following h, docs/noise-splats.md.) Prefixes, as
// random_dots.
std::vector<Dot> poisson_dots(SplatRng& rng, int n, double R, const RadialWeight* weight);

// Mitchell's jittered dithering (8.2.4, DESIGN.md) on a grid over the
// disc's square with 16 cells per wanted dot, visited left to right, top to
// bottom; a dot goes at the jittered cell centre where the potential
// reaches the threshold. ThresholdByWeight: the threshold is 1/2 / w (a dot
// needs more potential away from the centre); IncrementByWeight: the
// potential's increment R is scaled by w (and the cells are 16 / mean(w) per
// wanted dot). Neither controls the count exactly (8.2.4): measured.
enum class DitherWeighting { None, ThresholdByWeight, IncrementByWeight };
std::vector<Dot> dither_dots(SplatRng& rng, int wanted, double R, const RadialWeight& weight, DitherWeighting mode);

// Radial stretching of uniform points (8.2.5): a uniform point of the unit
// disc at radius rho moves to the radius r whose share of the weighted area,
// int_0^r w(s) s ds / int_0^R w(s) s ds, is rho^2, so the density follows w.
class RadialStretch {
 public:
  // The inverse tabulated from w (monotone: a binary search in the running
  // integral and linear interpolation between its samples).
  RadialStretch(const RadialWeight& weight, double R, int samples = 4096);
  double radius(double rho) const;

 private:
  double R_;
  std::vector<double> cumulative_;  // int_0^{R i / samples} w s ds, normalised to end at 1
};

// The thesis's closed form for a Gaussian weight exp(-r^2 / (2 sigma^2)),
// truncated at R: r = sigma sqrt(-2 ln(1 - rho^2 (1 - exp(-R^2 / (2 sigma^2))))).
// (The thesis's sqrt(ln(4 / (4 - 4 k rho^2 + k^2 rho^4))) is this with
// sigma = 1 and k = 2 (1 - exp(-R^2 / 2)).)
double gaussian_stretch_radius(double rho, double sigma, double R);

// n stretched dots: uniform points of the unit disc moved by `radius`.
std::vector<Dot> stretched_dots(SplatRng& rng, int n, const std::function<double(double)>& radius);

}  // namespace refsplat
