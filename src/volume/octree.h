// An octree over a grid's points (thesis 5.2, 6.5).
//
// The hierarchy is implicit: the node (level, x, y, z) covers the points
// [x 2^level, (x + 1) 2^level) on the first axis (likewise y, z), and level 0
// nodes are the grid points themselves. Only nodes that contain grid points
// exist (the per-level node counts are ceil(dims / 2^level)), so there are
// no empty subtrees; a grid that is not a power of two per axis simply has
// partial nodes at its upper edges.
//
// Every node has a stable unique id, its position in the hierarchy:
// (level << 58) | morton(x, y, z). It depends neither on the view, nor on the
// grid's size, nor on the thread count; it seeds every per-splat random
// number (thesis 6.5).
//
// For chosen scalar fields (the selection variables) each node at levels >= 1
// keeps the range (min, max) of the non-missing values below it, so that a
// traversal skips whole subtrees a selection excludes: about 8/7 of 8 bytes
// per 8 points, 1.1 bytes per point per field.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "volume/field.h"

namespace refsplat {

class Octree {
 public:
  // threads: 0 = all cores. Fields must be scalar and on this grid.
  explicit Octree(const Grid& grid, std::vector<const Field*> range_fields = {}, int threads = 0);

  const Grid& grid() const { return *grid_; }
  int top_level() const { return top_; }
  const std::array<int, 3>& level_dims(int level) const { return level_dims_[size_t(level)]; }
  bool exists(int level, int x, int y, int z) const {
    const auto& d = level_dims_[size_t(level)];
    return x >= 0 && y >= 0 && z >= 0 && x < d[0] && y < d[1] && z < d[2];
  }

  static uint64_t node_id(int level, uint32_t x, uint32_t y, uint32_t z);
  static uint64_t point_id(int i, int j, int k) { return node_id(0, uint32_t(i), uint32_t(j), uint32_t(k)); }

  // The range slot of a field, or -1 when this octree keeps no ranges for it.
  int slot(const Field& f) const;
  // (min, max) of the field's non-missing values under a node of level >= 1;
  // (+inf, -inf) when all are missing.
  const float* range(int slot, int level, int x, int y, int z) const {
    const auto& d = level_dims_[size_t(level)];
    return &ranges_[size_t(slot)][size_t(level)][2 * ((size_t(z) * size_t(d[1]) + size_t(y)) * size_t(d[0]) + size_t(x))];
  }

  // Bytes held beyond the field data.
  size_t memory_bytes() const;

 private:
  const Grid* grid_;
  int top_ = 0;
  std::vector<std::array<int, 3>> level_dims_;
  std::vector<const Field*> fields_;
  std::vector<std::vector<std::vector<float>>> ranges_;  // [slot][level] -> (min, max) per node
};

}  // namespace refsplat
