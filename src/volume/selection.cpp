#include "volume/selection.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace refsplat {

Selection& Selection::require(const Field& f) {
  required_.push_back(&f);
  return *this;
}

Selection& Selection::value_range(const Field& f, float lo, float hi) {
  if (f.kind != FieldKind::Scalar) throw std::invalid_argument("value range needs a scalar field, '" + f.name + "' is not");
  if (std::isnan(lo) || std::isnan(hi) || lo > hi) throw std::invalid_argument("value range needs lo <= hi");
  ranges_.push_back({&f, lo, hi});
  return *this;
}

Selection& Selection::contour_band(const Field& f, const Field& grad_magnitude, float c, float width) {
  if (f.kind != FieldKind::Scalar || grad_magnitude.kind != FieldKind::Scalar)
    throw std::invalid_argument("contour band needs a scalar field and its gradient magnitude");
  if (!std::isfinite(c) || !(width > 0) || !std::isfinite(width))
    throw std::invalid_argument("contour band needs a finite value and a positive width");
  bands_.push_back({&f, &grad_magnitude, c, width});
  return *this;
}

Selection& Selection::stride(int k) {
  if (k < 1) throw std::invalid_argument("stride must be at least 1");
  stride_ = k;
  return *this;
}

Selection& Selection::point_mask(std::shared_ptr<const std::vector<uint8_t>> keep) {
  if (mask_) throw std::invalid_argument("a selection takes one point mask");
  mask_ = std::move(keep);
  return *this;
}

bool Selection::may_contain(const Octree& o, int level, int x, int y, int z) const {
  if (level == 0) return true;  // points are tested one by one
  if (stride_ > 1) {
    const int xyz[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
      const int lo = xyz[a] << level, hi = std::min(((xyz[a] + 1) << level), o.grid().dim(a)) - 1;
      if ((hi / stride_) * stride_ < lo) return false;
    }
  }
  for (const RangeCond& r : ranges_) {
    const int s = o.slot(*r.field);
    if (s < 0) continue;
    const float* m = o.range(s, level, x, y, z);
    if (m[1] < r.lo || m[0] > r.hi) return false;  // also when all missing (+inf, -inf)
  }
  for (const BandCond& b : bands_) {
    const int sf = o.slot(*b.field), sg = o.slot(*b.grad);
    if (sf < 0 || sg < 0) continue;
    const float* f = o.range(sf, level, x, y, z);
    const float* g = o.range(sg, level, x, y, z);
    if (f[0] > f[1]) return false;  // all missing
    const float dist = b.c < f[0] ? f[0] - b.c : (b.c > f[1] ? b.c - f[1] : 0.0f);
    if (dist > 0.0f && !(dist < b.width * g[1])) return false;
  }
  return true;
}

}  // namespace refsplat
