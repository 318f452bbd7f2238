// Which grid points become splats: a value range on any scalar, a contour
// band |f - c| / |grad f| < width (thesis 7.3), a stride, and points where
// required fields are missing are always skipped. Conditions combine with
// "and". Each condition also answers conservatively for a whole octree
// subtree, so traversals skip what cannot contain a selected point.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "volume/octree.h"

namespace refsplat {

class Selection {
 public:
  // Points where f is missing are skipped.
  Selection& require(const Field& f);
  // lo <= f <= hi (and f present).
  Selection& value_range(const Field& scalar, float lo, float hi);
  // |f - c| < width * |grad f| (a point with zero gradient is selected only
  // where f == c), with grad_magnitude = |grad f| (see derived.h).
  Selection& contour_band(const Field& f, const Field& grad_magnitude, float c, float width);
  // Every k-th point along each axis (i, j, k all multiples of stride).
  Selection& stride(int k);
  // Only points p with keep[p] != 0 (a technique's own per-point test, made
  // once per scene: Hair Splats' contour band at jittered starts).
  Selection& point_mask(std::shared_ptr<const std::vector<uint8_t>> keep);

  bool accepts(const Grid& g, size_t p, int i, int j, int k) const {
    // (i, j, k) index g; a window's stride counts in its whole grid's indices.
    if (stride_ > 1 && ((i + g.offset()[0]) % stride_ || (j + g.offset()[1]) % stride_ || (k + g.offset()[2]) % stride_))
      return false;
    if (mask_ && (*mask_)[p] == 0) return false;
    for (const Field* f : required_)
      if (f->missing != 0 && f->is_missing(p)) return false;  // complete fields need no look
    for (const RangeCond& r : ranges_) {
      const float v = r.field->data[p];
      if (!(v >= r.lo && v <= r.hi)) return false;
    }
    for (const BandCond& b : bands_) {
      const float v = b.field->data[p], gm = b.grad->data[p];
      const float d = v > b.c ? v - b.c : b.c - v;
      if (!(d < b.width * gm || d == 0.0f)) return false;
    }
    return true;
  }

  // False only when no point under the node can be selected.
  bool may_contain(const Octree& o, int level, int x, int y, int z) const;

 private:
  struct RangeCond {
    const Field* field;
    float lo, hi;
  };
  struct BandCond {
    const Field* field;
    const Field* grad;
    float c, width;
  };
  std::vector<const Field*> required_;
  std::vector<RangeCond> ranges_;
  std::vector<BandCond> bands_;
  int stride_ = 1;
  std::shared_ptr<const std::vector<uint8_t>> mask_;
};

}  // namespace refsplat
