// The points a traversal hands to the splat generators: for each selected
// grid point, in drawing order, everything the generators need to know about
// where it is, derived once here instead of in every generator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "volume/grid.h"
#include "volume/octree.h"

namespace refsplat {

struct SplatPoint {
  uint32_t index;       // the grid's linear index (into a field's values)
  int i, j, k;          // grid indices (of a window, in the window: grid.h)
  uint64_t node_id;     // the point's octree id: seeds its random numbers (thesis 6.5)
  glm::dvec3 position;  // world coordinates

  static SplatPoint at(const Grid& grid, uint32_t index) {
    const auto& d = grid.dims();
    const uint32_t nx = uint32_t(d[0]), ny = uint32_t(d[1]);
    SplatPoint p;
    p.index = index;
    p.i = int(index % nx);
    p.j = int(index / nx % ny);
    p.k = int(index / (nx * ny));
    // A window's points keep their whole grid's ids (grid.h).
    const auto& off = grid.offset();
    p.node_id = Octree::point_id(p.i + off[0], p.j + off[1], p.k + off[2]);
    p.position = grid.position(p.i, p.j, p.k);
    return p;
  }
};

// The drawing order (grid indices, as back_to_front() returns it) seen as
// SplatPoints. It holds no copy: 4 bytes a point stay 4 bytes a point.
class SplatPoints {
 public:
  SplatPoints(const Grid& grid, std::span<const uint32_t> order) : grid_(&grid), order_(order) {}
  size_t size() const { return order_.size(); }
  bool empty() const { return order_.empty(); }
  SplatPoint operator[](size_t n) const { return SplatPoint::at(*grid_, order_[n]); }
  const Grid& grid() const { return *grid_; }

 private:
  const Grid* grid_;
  std::span<const uint32_t> order_;
};

}  // namespace refsplat
