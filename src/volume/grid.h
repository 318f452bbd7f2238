// Structured grids: regular (origin + spacing per axis) and rectilinear (one
// coordinate array per axis). Data lives at the nodes, indexed (i, j, k)
// with i fastest. A curvilinear grid is demoted to its ijk lattice by a
// reader (thesis 2.1), giving a regular grid of unit spacing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace refsplat {

// The largest grid accepted (points per axis), so that point indices and
// octree codes fit their integer types.
constexpr int kMaxGridAxis = 1 << 16;
constexpr uint64_t kMaxGridPoints = uint64_t(1) << 32;

class Grid {
 public:
  Grid() = default;
  // Throws std::invalid_argument for empty or oversized dims, or spacings
  // that are zero or not finite.
  static Grid regular(std::array<int, 3> dims, glm::dvec3 origin = {0, 0, 0}, glm::dvec3 spacing = {1, 1, 1});
  // Coordinates must be finite and strictly monotonic (increasing or
  // decreasing, as pressure levels are) along each axis.
  static Grid rectilinear(std::vector<double> x, std::vector<double> y, std::vector<double> z);

  const std::array<int, 3>& dims() const { return dims_; }
  int dim(int axis) const { return dims_[axis]; }
  size_t point_count() const { return size_t(dims_[0]) * size_t(dims_[1]) * size_t(dims_[2]); }
  size_t index(int i, int j, int k) const { return (size_t(k) * size_t(dims_[1]) + size_t(j)) * size_t(dims_[0]) + size_t(i); }
  bool is_regular() const { return regular_; }

  // World coordinate of index n along an axis, and the node position.
  double coord(int axis, int n) const { return coords_[axis][size_t(n)]; }
  glm::dvec3 position(int i, int j, int k) const { return {coord(0, i), coord(1, j), coord(2, k)}; }
  // The distance between neighbouring nodes around n (one-sided at the
  // ends; 1 for an axis with a single node), always positive.
  double spacing_at(int axis, int n) const;
  // The cell of node n along an axis: halfway to each neighbour, and half a
  // spacing beyond the ends. Returned as (low, high) world coordinates.
  std::array<double, 2> cell(int axis, int n) const;
  // True when world coordinates increase with the index along the axis.
  bool increasing(int axis) const { return increasing_[axis]; }
  // World-space bounds of all cells.
  glm::dvec3 lower() const;
  glm::dvec3 upper() const;
  // The smallest node spacing over the axes (a "grid unit" for sizes). A
  // window keeps its whole grid's, so that sizes do not change with it.
  double min_spacing() const;

  // The nodes [lo, hi) of this grid as a grid of their own, with the same
  // coordinates bit for bit, the same unit and, on an axis it spans whole,
  // the same period: what a rank holds of a volume too big for one node
  // (bricks read from their hyperslabs, docs/clusters.md). Throws
  // std::invalid_argument for an empty or out-of-range box.
  Grid window(std::array<int, 3> lo, std::array<int, 3> hi) const;
  // Where node (0, 0, 0) lies in the grid this one is a window of (0 for a
  // whole grid); octree ids and strides count in the whole grid's indices.
  const std::array<int, 3>& offset() const { return offset_; }

  // A periodic axis (a global longitude: CF degrees_east spanning 360): the
  // node after the last is the first again, `period` further along. 0 when
  // the axis is not periodic. Derived fields and isosurfaces wrap across it.
  double period(int axis) const { return period_[axis]; }
  // Throws std::invalid_argument unless the axis has at least 3 nodes,
  // uniform steps, and steps * nodes equal to the period (to 1e-6).
  Grid& set_period(int axis, double period);
  // The coordinate of node n + 1 as seen from node n, and of n - 1: across
  // the seam of a periodic axis, one period beyond.
  double coord_after(int axis, int n) const;
  double coord_before(int axis, int n) const;

 private:
  std::array<int, 3> dims_{0, 0, 0};
  std::array<std::vector<double>, 3> coords_;
  std::array<bool, 3> increasing_{true, true, true};
  bool regular_ = true;
  std::array<double, 3> period_{0, 0, 0};
  std::array<int, 3> offset_{0, 0, 0};
  // min_spacing(), found when the grid is made (a generator asks once per
  // splat: the scan was 0.6 % of a line-bundle frame); a window's is its
  // whole grid's. 0 (a default grid): scan.
  double unit_ = 0;
};

}  // namespace refsplat
