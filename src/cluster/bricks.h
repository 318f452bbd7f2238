// Sort-last bricked rendering (docs/clusters.md). The volume is cut into
// bricks that are octree subtrees, so that their visibility order for any
// view is the octree's; each brick is drawn into a layer of its own, and
// the layers are folded over the opaque part of the frame in that order.
//
// A layer holds, per pixel of the brick's screen rectangle and per channel,
// what the brick's fragments add (`add`) and what they keep of what lies
// behind (`keep`): drawing the brick over a destination D gives
// add + keep * D exactly, in real arithmetic, for every blend whose factors
// do not read the destination (GL's result = s * src + d * dst, applied
// fragment by fragment, is affine in dst). Both come from the same GL
// raster: `add` is the brick drawn over transparent black, `keep` the brick
// drawn over white with its source factor set to ZERO. The fold is then a
// per-pixel sequence that depends on the bricks and the view only, never on
// how many ranks drew them, so the image is the same for any rank count.
// It is not the unbricked image, because the sum is associated differently
// in floating point (docs/clusters.md measures it).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "raster/drawlist.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "volume/camera.h"
#include "volume/grid.h"
#include "volume/octree.h"

namespace refsplat {

// The octree's nodes `levels` below its root: 8^levels of them for a grid
// with as many octree levels on every axis, fewer for a flat grid (only
// nodes with points exist). Brick b is nodes[b], in (z, y, x) order.
struct BrickSet {
  int level = 0;  // the bricks' octree level
  std::vector<std::array<int, 3>> nodes;
  int brick_of(int i, int j, int k) const;  // the brick holding grid point (i, j, k)
  int index(const std::array<int, 3>& node) const { return (node[2] * dims[1] + node[1]) * dims[0] + node[0]; }

  std::array<int, 3> dims;  // bricks per axis
};

// K = 8^levels bricks. Throws std::invalid_argument when K is not a power
// of eight, or when the octree has fewer than `levels` levels.
BrickSet make_bricks(const Octree& octree, int k);

// The bricks in back-to-front order for the camera (indices into nodes).
std::vector<int> brick_order(const BrickSet& bricks, const Octree& octree, const Camera& camera);
// Each brick's place in that order.
std::vector<int> brick_positions(const BrickSet& bricks, const Octree& octree, const Camera& camera);

// The grid points [lo, hi) of brick b.
struct BrickBox {
  std::array<int, 3> lo, hi;
  uint64_t points() const { return uint64_t(hi[0] - lo[0]) * uint64_t(hi[1] - lo[1]) * uint64_t(hi[2] - lo[2]); }
};
BrickBox brick_box(const BrickSet& bricks, size_t b, const Grid& grid);

// A brick's cost for the assignment: `points` (its splats) times their size
// on screen, which grows with the square of the pixels per unit length at
// the box's centre (near bricks draw bigger splats). Points alone left a
// 128^3 frame's two ranks at 1.42 and 1.97 s.
uint64_t brick_cost(uint64_t points, const BrickBox& box, const Grid& grid, const Camera& camera);

// The points of the drawing order, brick by brick, each brick's in the
// order they come.
std::vector<std::vector<uint32_t>> split_by_brick(const BrickSet& bricks, const Grid& grid,
                                                  std::span<const uint32_t> order);

// The rank that draws each brick: the costliest first, each to the rank
// with the least cost so far (ties: the lower rank). Deterministic.
std::vector<int> assign_bricks(std::span<const uint64_t> cost, int ranks);

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1), window rows (bottom-up)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  size_t pixels() const { return empty() ? 0 : size_t(width()) * size_t(height()); }
};

PixelRect intersect(const PixelRect& a, const PixelRect& b);

struct Layer {
  int brick = -1;
  PixelRect rect;
  // 4 planes (R, G, B, A) of rect.pixels() each, rows bottom-up.
  std::vector<float> add, keep;
};

// The pixels the DrawList's primitives can touch, clipped to its image.
PixelRect drawn_rect(const DrawList& dl);

// Draws a brick's DrawList (splats, no clear) into its layer, depth-tested
// against base's depth plane. The DrawList's states are changed (for the
// `keep` pass). `scratch` is a framebuffer of the image's size, reused
// between bricks. Throws std::invalid_argument for a blend factor that
// reads the destination (the layers cannot hold it).
Layer render_layer(int brick, DrawList& dl, const Framebuffer& base, Framebuffer& scratch, const RasterOptions& options);

// Folds the layers, back to front, over the Float32 framebuffer's rows
// [y0, y1): colour = add + keep * colour, per pixel and channel, where a
// layer covers the pixel.
void fold_layers(Framebuffer& fb, std::span<const Layer* const> back_to_front, int y0, int y1);

}  // namespace refsplat
