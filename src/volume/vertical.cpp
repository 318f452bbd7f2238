#include "volume/vertical.h"

#include <cmath>
#include <stdexcept>
#include <vector>
#include "util/pinned_math.h"

namespace refsplat {

VerticalAxis parse_vertical_axis(const std::string& s) {
  if (s == "coordinate") return VerticalAxis::Coordinate;
  if (s == "index") return VerticalAxis::Index;
  if (s == "log") return VerticalAxis::Log;
  throw std::invalid_argument("unknown vertical axis '" + s + "' (coordinate, index or log)");
}

namespace {

// x and y are kept as they are, periodic ones too.
Grid keep_periods(const Grid& from, Grid to) {
  for (int a = 0; a < 2; ++a)
    if (from.period(a) > 0) to.set_period(a, from.period(a));
  return to;
}

}  // namespace

Grid remap_vertical(const Grid& g, VerticalAxis axis, double scale, bool positive_down) {
  if (!(scale > 0) || !std::isfinite(scale)) throw std::invalid_argument("the z scale must be a finite number > 0");
  const int nz = g.dim(2);
  // Index: k rises with the level when the coordinate moves upward with k.
  const double index_sign = g.increasing(2) != positive_down ? 1.0 : -1.0;
  std::vector<double> z(static_cast<size_t>(nz));
  for (int k = 0; k < nz; ++k) {
    const double c = g.coord(2, k);
    if (axis == VerticalAxis::Log && !(c > 0))
      throw std::invalid_argument("a log vertical axis needs z coordinates > 0; level " + std::to_string(k) + " is " +
                                  std::to_string(c));
    const double drawn = axis == VerticalAxis::Coordinate ? (positive_down ? -c : c)
                         : axis == VerticalAxis::Index    ? index_sign * double(k)
                                                          : -pm::logd(c);
    z[size_t(k)] = drawn * scale;
  }
  // Regular stays regular where z is still evenly spaced (index always is;
  // a scaled regular coordinate is too).
  const bool even_z = axis == VerticalAxis::Index || (axis == VerticalAxis::Coordinate && g.is_regular());
  if (g.is_regular() && even_z) {
    const glm::dvec3 origin{g.coord(0, 0), g.coord(1, 0), z[0]};
    const glm::dvec3 spacing{g.dim(0) > 1 ? g.coord(0, 1) - g.coord(0, 0) : 1.0,
                             g.dim(1) > 1 ? g.coord(1, 1) - g.coord(1, 0) : 1.0, nz > 1 ? z[1] - z[0] : scale};
    return keep_periods(g, Grid::regular(g.dims(), origin, spacing));
  }
  std::vector<double> x(size_t(g.dim(0))), y(size_t(g.dim(1)));
  for (int i = 0; i < g.dim(0); ++i) x[size_t(i)] = g.coord(0, i);
  for (int j = 0; j < g.dim(1); ++j) y[size_t(j)] = g.coord(1, j);
  return keep_periods(g, Grid::rectilinear(std::move(x), std::move(y), std::move(z)));
}

namespace {

// The data's own z at every node, as "height" keeps it.
std::vector<float> heights(const Grid& g) {
  std::vector<float> h(g.point_count());
  const auto& d = g.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) h[g.index(i, j, k)] = float(g.coord(2, k));
  return h;
}

}  // namespace

Volume drawn_window(Volume data_window, const Grid& drawn) {
  const Grid& g = data_window.grid();
  std::array<int, 3> lo = g.offset(), hi;
  for (int a = 0; a < 3; ++a) hi[size_t(a)] = lo[size_t(a)] + g.dim(a);
  Volume out(drawn.window(lo, hi));
  for (const Field& f : data_window.fields()) out.add(f);
  out.add_scalar("height", heights(g));
  return out;
}

Volume drawn_volume(Volume v, VerticalAxis axis, double scale, bool positive_down) {
  std::vector<float> h = heights(v.grid());
  if (remaps_vertical(axis, scale, positive_down)) {
    Volume drawn(remap_vertical(v.grid(), axis, scale, positive_down));
    for (const Field& f : v.fields()) drawn.add(f);
    v = std::move(drawn);
  }
  v.add_scalar("height", std::move(h));
  return v;
}

}  // namespace refsplat
