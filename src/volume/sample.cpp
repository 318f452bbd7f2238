#include "volume/sample.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace refsplat {

namespace {

// The cell of p along one axis: the lower node n (0 <= n < dim - 1, or 0 on
// a one-node axis) and the weight t of node n + 1, in [0, 1].
struct AxisCell {
  int n;
  double t;
};

AxisCell locate(const Grid& g, int axis, double x) {
  const int dim = g.dim(axis);
  if (dim == 1) return {0, 0.0};
  // Binary search on the coordinates, increasing or decreasing.
  const bool up = g.increasing(axis);
  auto before = [&](int n) { return up ? g.coord(axis, n) <= x : g.coord(axis, n) >= x; };
  int lo = 0, hi = dim - 1;  // invariant: the cell is in [lo, hi)
  if (!before(0)) return {0, 0.0};
  if (before(dim - 1)) return {dim - 2, 1.0};
  if (g.is_regular()) {
    // Uniform steps: a first guess from the step, then the same cell the
    // search would find (the last node at or before x).
    const double step = g.coord(axis, 1) - g.coord(axis, 0);
    lo = std::clamp(int(std::floor((x - g.coord(axis, 0)) / step)), 0, dim - 2);
    while (lo > 0 && !before(lo)) --lo;
    while (lo + 1 < dim - 1 && before(lo + 1)) ++lo;
  } else {
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      (before(mid) ? lo : hi) = mid;
    }
  }
  const double a = g.coord(axis, lo), b = g.coord(axis, lo + 1);
  return {lo, std::clamp((x - a) / (b - a), 0.0, 1.0)};
}

template <int C, class Out>
std::optional<Out> sample(const Grid& g, const Field& f, const glm::dvec3& p) {
  const std::array<AxisCell, 3> c{locate(g, 0, p.x), locate(g, 1, p.y), locate(g, 2, p.z)};
  std::array<double, C> acc{};
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1;
    int idx[3];
    for (int a = 0; a < 3; ++a) {
      const bool high = (corner >> a) & 1;
      w *= high ? c[a].t : 1 - c[a].t;
      idx[a] = c[a].n + (high && g.dim(a) > 1 ? 1 : 0);
    }
    if (w == 0) continue;
    const size_t pt = g.index(idx[0], idx[1], idx[2]);
    if (f.is_missing(pt)) return std::nullopt;
    for (int k = 0; k < C; ++k) acc[size_t(k)] += w * double(f.data[size_t(C) * pt + size_t(k)]);
  }
  if constexpr (C == 1) {
    return acc[0];
  } else {
    return glm::dvec3(acc[0], acc[1], acc[2]);
  }
}

}  // namespace

std::optional<double> sample_scalar(const Grid& grid, const Field& scalar, const glm::dvec3& p) {
  return sample<1, double>(grid, scalar, p);
}

std::optional<glm::dvec3> sample_vector(const Grid& grid, const Field& vectors, const glm::dvec3& p) {
  return sample<3, glm::dvec3>(grid, vectors, p);
}

}  // namespace refsplat
