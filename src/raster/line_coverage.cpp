#include "raster/line_coverage.h"
#include "raster/line_coverage_p.h"

#include <cmath>

namespace refsplat {

bool make_smooth_line_geometry(float x0, float y0, float x1, float y1, float width, SmoothLineGeometry& g) {
  const double dx = double(x1) - double(x0), dy = double(y1) - double(y0);
  const double len = std::sqrt(dx * dx + dy * dy);
  if (!(len >= 1e-6)) return false;
  g.x0 = x0;
  g.y0 = y0;
  g.ux = float(dx / len);
  g.uy = float(dy / len);
  g.len = float(len);
  g.hw = 0.5f * width;
  g.precise = len > kPreciseLineLength;
  g.ux_d = dx / len;
  g.uy_d = dy / len;
  g.len_d = len;
  return true;
}

float smooth_line_coverage(const SmoothLineGeometry& g, int px, int py) { return detail::coverage(g, px, py); }

float smooth_line_parameter(const SmoothLineGeometry& g, int px, int py) { return detail::parameter(g, px, py); }

}  // namespace refsplat
