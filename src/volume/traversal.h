// Back-to-front traversal of the selected points for a camera.
//
// DrawOrder::Octree is the thesis's order (5.2): at every node the children
// are visited farthest first, which is a valid visibility order for the
// cells (the box of one grid spacing around each point) in orthographic and
// perspective views, eye inside or outside the volume. In orthographic views
// with no view component along an axis, children tied in depth on that axis
// are not walked one after the other (a seam where footprints overlap):
// the walk orders the columns along the tied axes, and a column's points,
// at one depth, go in grid-index order (docs/volume.md).
//
// DrawOrder::DepthSorted sorts the points by the depth of their centres
// (distance along the view direction; distance from the eye in perspective),
// farthest first, ties broken by grid index. Splat footprints are wider than
// cells, so neither order draws every overlapping pair farther-first; the
// octree order changes less abruptly under rotation, the sorted order pops
// less for large footprints (thesis 3.6, 5.4).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "volume/camera.h"
#include "volume/selection.h"

namespace refsplat {

enum class DrawOrder { Octree, DepthSorted };

// Grid linear indices of the selected points, the first to draw first. The
// result does not depend on the thread count (0 = all cores).
std::vector<uint32_t> back_to_front(const Octree& octree, const Camera& camera, const Selection& selection,
                                    DrawOrder order = DrawOrder::Octree, int threads = 0);
// The same into `out`, reusing its memory: a frame loop that keeps `out`
// avoids reallocating (and page-faulting) tens of megabytes per frame.
void back_to_front(const Octree& octree, const Camera& camera, const Selection& selection, DrawOrder order,
                   int threads, std::vector<uint32_t>& out);

// The selected points of one node's subtree (octree level and indices) in
// the order back_to_front() gives them, which is the whole order with the
// other points left out. `held` is the grid the selection's fields are on
// and the result indexes: the octree's, or a window of it (Grid::window)
// that holds the subtree, as a rank holds its bricks (src/cluster/). The
// octree then needs no ranges: it gives the order, the window the data.
std::vector<uint32_t> back_to_front_in_node(const Octree& octree, const Grid& held, const Camera& camera,
                                            const Selection& selection, DrawOrder order, int level,
                                            const std::array<int, 3>& node, int threads = 0);

// The octree's nodes of one level, farthest first in the walk's order: a
// visibility order of their boxes (bricks, src/cluster/), whatever the
// selection. The result depends on the camera alone.
std::vector<std::array<int, 3>> nodes_back_to_front(const Octree& octree, const Camera& camera, int level);

}  // namespace refsplat
