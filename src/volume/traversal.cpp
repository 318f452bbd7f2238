#include "volume/traversal.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "util/threads.h"

namespace refsplat {

namespace {

class Walker {
 public:
  // `held` is the grid the selection's fields are on and the points index:
  // the octree's, or a window of it (Grid::window) holding the subtrees
  // walked.
  Walker(const Octree& o, const Camera& cam, const Selection& sel, const Grid& held)
      : o_(o), g_(o.grid()), held_(held), sel_(sel), cam_(cam) {
    perspective_ = cam.projection() == Projection::Perspective;
    for (int a = 0; a < 3; ++a) {
      const double sign = g_.increasing(a) ? 1.0 : -1.0;
      // Orthographic: the high-index child is nearer when +index points
      // back towards the eye.
      ortho_high_near_[a] = cam.direction()[a] * sign < 0;
    }
  }

  // Bit a set when the high-index child of the node is nearer on axis a.
  int near_mask(int level, int x, int y, int z) const {
    const int xyz[3] = {x, y, z};
    int m = 0;
    for (int a = 0; a < 3; ++a) {
      bool high_near;
      if (!perspective_) {
        high_near = ortho_high_near_[a];
      } else {
        const int mid = (2 * xyz[a] + 1) << (level - 1);
        if (mid >= g_.dim(a)) continue;  // no high child: nothing to order
        const double split = 0.5 * (g_.coord(a, mid - 1) + g_.coord(a, mid));
        high_near = g_.increasing(a) ? cam_.eye()[a] > split : cam_.eye()[a] < split;
      }
      if (high_near) m |= 1 << a;
    }
    return m;
  }

  void visit(int level, int x, int y, int z, std::vector<uint32_t>& out) const {
    if (!sel_.may_contain(o_, level, x, y, z)) return;
    const int near = near_mask(level, x, y, z);
    if (level == 1) {
      for (int i = 7; i >= 0; --i) {
        const int c = i ^ near;
        const int px = 2 * x + (c & 1), py = 2 * y + ((c >> 1) & 1), pz = 2 * z + (c >> 2);
        if (px >= g_.dim(0) || py >= g_.dim(1) || pz >= g_.dim(2)) continue;
        point(px, py, pz, out);
      }
      return;
    }
    for (int i = 7; i >= 0; --i) {
      const int c = i ^ near;
      const int cx = 2 * x + (c & 1), cy = 2 * y + ((c >> 1) & 1), cz = 2 * z + (c >> 2);
      if (o_.exists(level - 1, cx, cy, cz)) visit(level - 1, cx, cy, cz, out);
    }
  }

  // A point by the octree's indices, if the selection takes it.
  void point(int px, int py, int pz, std::vector<uint32_t>& out) const {
    const auto& off = held_.offset();
    const int i = px - off[0], j = py - off[1], k = pz - off[2];
    const size_t p = held_.index(i, j, k);
    if (sel_.accepts(held_, p, i, j, k)) out.push_back(uint32_t(p));
  }

  // The nodes of `level` in back-to-front order (for splitting the work).
  void collect(int level, int at, int x, int y, int z, std::vector<std::array<int, 3>>& out) const {
    if (!sel_.may_contain(o_, at, x, y, z)) return;
    if (at == level) {
      out.push_back({x, y, z});
      return;
    }
    const int near = near_mask(at, x, y, z);
    for (int i = 7; i >= 0; --i) {
      const int c = i ^ near;
      const int cx = 2 * x + (c & 1), cy = 2 * y + ((c >> 1) & 1), cz = 2 * z + (c >> 2);
      if (o_.exists(at - 1, cx, cy, cz)) collect(level, at - 1, cx, cy, cz, out);
    }
  }

 private:
  const Octree& o_;
  const Grid& g_;
  const Grid& held_;
  const Selection& sel_;
  const Camera& cam_;
  bool perspective_;
  bool ortho_high_near_[3];
};

// An orthographic view direction with no component along an axis ties the
// octree's children on that axis: they lie at the same depth, and the walk
// draws one whole subtree, then its twin beside it, so near splats of the
// first come before far splats of the second where their footprints
// overlap, a faint line every subtree edge. Below this, a component counts
// as none (an orbit's 90-degree frames have cosines of 6e-17).
constexpr double kTiedAxis = 1e-12;

// The seam-free octree order for an orthographic view with tied axes: the
// octree's order of the columns along the tied axes (the same walk with the
// tied axes collapsed), and within a column, whose points lie at one depth,
// grid index order, which is the same everywhere (no jumps at subtree edges).
// Both orders are valid visibility orders for the cells.
void order_tied_columns(const Octree& octree, const Grid& held, const Camera& camera, std::vector<uint32_t>& out,
                        tbb::task_arena& arena) {
  const Grid& g = octree.grid();
  bool tied[3], high_near[3];
  for (int a = 0; a < 3; ++a) {
    tied[a] = std::fabs(camera.direction()[a]) < kTiedAxis;
    high_near[a] = camera.direction()[a] * (g.increasing(a) ? 1.0 : -1.0) < 0;  // as Walker
  }
  struct Key {
    uint64_t column;  // the walk's rank of the point's column, larger first
    uint32_t index;
  };
  thread_local std::vector<Key> kept_keys;
  std::vector<Key>& keys = kept_keys;
  keys.resize(out.size());
  // Points index `held`; their codes count in the octree's indices. The
  // index order within a window is the whole grid's (the tie-break).
  const auto& d = held.dims();
  const auto& off = held.offset();
  const int top = octree.top_level();
  arena.execute([&] {
    tbb::parallel_for(size_t(0), out.size(), [&](size_t n) {
      const uint32_t p = out[n];
      const uint32_t xyz[3] = {p % uint32_t(d[0]) + uint32_t(off[0]), p / uint32_t(d[0]) % uint32_t(d[1]) + uint32_t(off[1]),
                               p / (uint32_t(d[0]) * uint32_t(d[1])) + uint32_t(off[2])};
      // The walk visits children in decreasing (child bits ^ near bits),
      // z the most significant bit, level by level from the root.
      uint64_t code = 0;
      for (int level = top - 1; level >= 0; --level)
        for (int a = 2; a >= 0; --a)
          if (!tied[a]) code = (code << 1) | (((xyz[a] >> level) & 1u) ^ uint32_t(high_near[a]));
      keys[n] = {code, p};
    });
    tbb::parallel_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
      return a.column > b.column || (a.column == b.column && a.index < b.index);
    });
  });
  for (size_t n = 0; n < keys.size(); ++n) out[n] = keys[n].index;
}

bool has_tied_axis(const Camera& camera) {
  if (camera.projection() != Projection::Orthographic) return false;
  for (int a = 0; a < 3; ++a)
    if (std::fabs(camera.direction()[a]) < kTiedAxis) return true;
  return false;
}

// What the walk leaves to a sort: tied columns, or the depth order.
void finish_order(const Octree& octree, const Grid& g, const Camera& camera, DrawOrder order, std::vector<uint32_t>& out,
                  tbb::task_arena& arena) {
  if (order == DrawOrder::Octree && has_tied_axis(camera)) order_tied_columns(octree, g, camera, out, arena);
  if (order == DrawOrder::DepthSorted) {
    struct Key {
      double depth;
      uint32_t index;
    };
    thread_local std::vector<Key> kept_keys;
    std::vector<Key>& keys = kept_keys;
    keys.resize(out.size());
    const auto& d = g.dims();
    arena.execute([&] {
      tbb::parallel_for(size_t(0), out.size(), [&](size_t n) {
        const uint32_t p = out[n];
        const int i = int(p % uint32_t(d[0])), j = int((p / uint32_t(d[0])) % uint32_t(d[1])),
                  k = int(p / (uint32_t(d[0]) * uint32_t(d[1])));
        keys[n] = {camera.sort_depth(g.position(i, j, k)), p};
      });
      // A total order (depth, then index), so the unstable parallel sort is
      // deterministic.
      tbb::parallel_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
        return a.depth > b.depth || (a.depth == b.depth && a.index < b.index);
      });
    });
    for (size_t n = 0; n < keys.size(); ++n) out[n] = keys[n].index;
  }
}

}  // namespace

std::vector<uint32_t> back_to_front(const Octree& octree, const Camera& camera, const Selection& selection,
                                    DrawOrder order, int threads) {
  std::vector<uint32_t> out;
  back_to_front(octree, camera, selection, order, threads, out);
  return out;
}

void back_to_front(const Octree& octree, const Camera& camera, const Selection& selection, DrawOrder order,
                   int threads, std::vector<uint32_t>& out) {
  const Grid& g = octree.grid();
  out.clear();
  const Walker w(octree, camera, selection, g);
  const int top = octree.top_level();
  const int nthreads = resolve_threads(threads);
  tbb::task_arena arena(nthreads);
  if (top == 0) {
    w.point(0, 0, 0, out);
  } else if (top < 4) {
    w.visit(top, 0, 0, 0, out);
  } else {
    // Subtrees three levels below the root, in back-to-front order, walked
    // in parallel into their own lists and joined in that order.
    const int split = top - 3;
    std::vector<std::array<int, 3>> nodes;
    w.collect(split, top, 0, 0, 0, nodes);
    // Per-subtree lists, kept between calls on this thread (see the header).
    // (A thread_local is not captured by a lambda: name it through a reference.)
    thread_local std::vector<std::vector<uint32_t>> kept_parts;
    std::vector<std::vector<uint32_t>>& parts = kept_parts;
    if (parts.size() < nodes.size()) parts.resize(nodes.size());
    for (size_t n = 0; n < nodes.size(); ++n) parts[n].clear();
    arena.execute([&] {
      tbb::parallel_for(size_t(0), nodes.size(), [&](size_t n) {
        const auto& c = nodes[n];
        if (split == 0) {
          w.point(c[0], c[1], c[2], parts[n]);
        } else {
          w.visit(split, c[0], c[1], c[2], parts[n]);
        }
      });
    });
    size_t total = 0;
    for (size_t n = 0; n < nodes.size(); ++n) total += parts[n].size();
    out.resize(total);
    // Join in order; the copies are independent, so run them in parallel.
    std::vector<size_t> start(nodes.size() + 1, 0);
    for (size_t n = 0; n < nodes.size(); ++n) start[n + 1] = start[n] + parts[n].size();
    arena.execute([&] {
      tbb::parallel_for(size_t(0), nodes.size(),
                        [&](size_t n) { std::copy(parts[n].begin(), parts[n].end(), out.begin() + start[n]); });
    });
  }
  finish_order(octree, g, camera, order, out, arena);
}

std::vector<uint32_t> back_to_front_in_node(const Octree& octree, const Grid& held, const Camera& camera,
                                            const Selection& selection, DrawOrder order, int level,
                                            const std::array<int, 3>& node, int threads) {
  if (level < 0 || level > octree.top_level() || !octree.exists(level, node[0], node[1], node[2]))
    throw std::invalid_argument("back_to_front_in_node: no such node");
  const auto& off = held.offset();
  for (int a = 0; a < 3; ++a) {
    const int lo = node[size_t(a)] << level, hi = std::min((node[size_t(a)] + 1) << level, octree.grid().dim(a));
    if (lo < off[a] || hi > off[a] + held.dim(a))
      throw std::invalid_argument("back_to_front_in_node: the node is not within the grid held");
  }
  std::vector<uint32_t> out;
  const Walker w(octree, camera, selection, held);
  if (level == 0)
    w.point(node[0], node[1], node[2], out);
  else
    w.visit(level, node[0], node[1], node[2], out);
  tbb::task_arena arena(resolve_threads(threads));
  finish_order(octree, held, camera, order, out, arena);
  return out;
}

std::vector<std::array<int, 3>> nodes_back_to_front(const Octree& octree, const Camera& camera, int level) {
  if (level < 0 || level > octree.top_level()) throw std::invalid_argument("nodes_back_to_front: no such level");
  const Selection everything;
  const Walker w(octree, camera, everything, octree.grid());
  std::vector<std::array<int, 3>> nodes;
  w.collect(level, octree.top_level(), 0, 0, 0, nodes);
  return nodes;
}

}  // namespace refsplat
