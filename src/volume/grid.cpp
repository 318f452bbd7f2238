#include "volume/grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace refsplat {

namespace {

void check_dims(const std::array<int, 3>& d) {
  uint64_t n = 1;
  for (int a = 0; a < 3; ++a) {
    if (d[a] < 1 || d[a] > kMaxGridAxis)
      throw std::invalid_argument("grid dimension " + std::to_string(d[a]) + " on axis " + "xyz"[a] +
                                  " is outside 1.." + std::to_string(kMaxGridAxis));
    n *= uint64_t(d[a]);
  }
  if (n > kMaxGridPoints) throw std::invalid_argument("grid has more than 2^32 points");
}

}  // namespace

Grid Grid::regular(std::array<int, 3> dims, glm::dvec3 origin, glm::dvec3 spacing) {
  check_dims(dims);
  Grid g;
  g.dims_ = dims;
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(origin[a]) || !std::isfinite(spacing[a]) || spacing[a] == 0)
      throw std::invalid_argument(std::string("grid spacing on axis ") + "xyz"[a] + " must be finite and non-zero");
    g.coords_[a].resize(size_t(dims[a]));
    for (int n = 0; n < dims[a]; ++n) g.coords_[a][size_t(n)] = origin[a] + spacing[a] * n;
    g.increasing_[a] = spacing[a] > 0;
  }
  g.regular_ = true;
  g.unit_ = g.min_spacing();
  return g;
}

Grid Grid::rectilinear(std::vector<double> x, std::vector<double> y, std::vector<double> z) {
  const std::array<int, 3> dims{int(std::min<size_t>(x.size(), kMaxGridAxis + 1)),
                                int(std::min<size_t>(y.size(), kMaxGridAxis + 1)),
                                int(std::min<size_t>(z.size(), kMaxGridAxis + 1))};
  check_dims(dims);
  Grid g;
  g.dims_ = dims;
  g.coords_ = {std::move(x), std::move(y), std::move(z)};
  for (int a = 0; a < 3; ++a) {
    const auto& c = g.coords_[a];
    for (double v : c)
      if (!std::isfinite(v)) throw std::invalid_argument(std::string("grid coordinate on axis ") + "xyz"[a] + " is not finite");
    const bool inc = c.size() < 2 || c[1] > c[0];
    for (size_t n = 1; n < c.size(); ++n)
      if (inc ? !(c[n] > c[n - 1]) : !(c[n] < c[n - 1]))
        throw std::invalid_argument(std::string("grid coordinates on axis ") + "xyz"[a] +
                                    " are not strictly monotonic at index " + std::to_string(n));
    g.increasing_[a] = inc;
  }
  g.regular_ = false;
  g.unit_ = g.min_spacing();
  return g;
}

double Grid::spacing_at(int axis, int n) const {
  const auto& c = coords_[axis];
  const int m = dims_[axis];
  if (m == 1) return 1.0;
  if (n == 0) return std::fabs(c[1] - c[0]);
  if (n == m - 1) return std::fabs(c[size_t(m - 1)] - c[size_t(m - 2)]);
  return 0.5 * std::fabs(c[size_t(n + 1)] - c[size_t(n - 1)]);
}

std::array<double, 2> Grid::cell(int axis, int n) const {
  const auto& c = coords_[axis];
  const int m = dims_[axis];
  const double v = c[size_t(n)];
  if (m == 1) return {v - 0.5, v + 0.5};
  const double before = n > 0 ? 0.5 * (c[size_t(n - 1)] + v) : v - 0.5 * (c[1] - c[0]);
  const double after = n < m - 1 ? 0.5 * (v + c[size_t(n + 1)]) : v + 0.5 * (c[size_t(m - 1)] - c[size_t(m - 2)]);
  return before < after ? std::array<double, 2>{before, after} : std::array<double, 2>{after, before};
}

glm::dvec3 Grid::lower() const {
  glm::dvec3 r;
  for (int a = 0; a < 3; ++a) r[a] = std::min(cell(a, 0)[0], cell(a, dims_[a] - 1)[0]);
  return r;
}

glm::dvec3 Grid::upper() const {
  glm::dvec3 r;
  for (int a = 0; a < 3; ++a) r[a] = std::max(cell(a, 0)[1], cell(a, dims_[a] - 1)[1]);
  return r;
}

double Grid::min_spacing() const {
  if (unit_ > 0) return unit_;
  double m = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (dims_[a] < 2) continue;
    for (int n = 1; n < dims_[a]; ++n) m = std::min(m, std::fabs(coords_[a][size_t(n)] - coords_[a][size_t(n - 1)]));
  }
  return m < 1e300 ? m : 1.0;
}

Grid Grid::window(std::array<int, 3> lo, std::array<int, 3> hi) const {
  for (int a = 0; a < 3; ++a)
    if (lo[a] < 0 || hi[a] > dims_[a] || lo[a] >= hi[a])
      throw std::invalid_argument(std::string("grid window: nodes [") + std::to_string(lo[a]) + ", " + std::to_string(hi[a]) +
                                  ") on axis " + "xyz"[a] + " are not within the grid's " + std::to_string(dims_[a]));
  Grid w = *this;
  for (int a = 0; a < 3; ++a) {
    w.dims_[a] = hi[a] - lo[a];
    w.coords_[a] = std::vector<double>(coords_[a].begin() + lo[a], coords_[a].begin() + hi[a]);
    w.offset_[a] = offset_[a] + lo[a];
    // A window that cuts a periodic axis has ends: it does not wrap.
    if (w.dims_[a] != dims_[a]) w.period_[a] = 0;
  }
  w.unit_ = min_spacing();
  return w;
}

Grid& Grid::set_period(int axis, double period) {
  const int m = dims_[axis];
  const auto& c = coords_[axis];
  if (!(period > 0) || !std::isfinite(period) || m < 3)
    throw std::invalid_argument("a periodic axis needs a period > 0 and at least 3 nodes");
  const double h = c[1] - c[0];
  for (int n = 2; n < m; ++n)
    if (std::fabs((c[size_t(n)] - c[size_t(n - 1)]) - h) > 1e-6 * std::fabs(h))
      throw std::invalid_argument("a periodic axis needs uniform steps");
  if (std::fabs(std::fabs(h) * m - period) > 1e-6 * period)
    throw std::invalid_argument("a periodic axis's steps must add up to its period");
  period_[axis] = period;
  return *this;
}

double Grid::coord_after(int axis, int n) const {
  if (n + 1 < dims_[axis] || period_[axis] == 0) return coord(axis, n + 1);
  return coord(axis, 0) + (increasing_[axis] ? period_[axis] : -period_[axis]);
}

double Grid::coord_before(int axis, int n) const {
  if (n > 0 || period_[axis] == 0) return coord(axis, n - 1);
  return coord(axis, dims_[axis] - 1) - (increasing_[axis] ? period_[axis] : -period_[axis]);
}

}  // namespace refsplat
