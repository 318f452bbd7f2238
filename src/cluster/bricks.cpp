#include "cluster/bricks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "volume/traversal.h"

namespace refsplat {

int BrickSet::brick_of(int i, int j, int k) const {
  return index({i >> level, j >> level, k >> level});
}

BrickSet make_bricks(const Octree& octree, int k) {
  int levels = 0, n = k;
  for (; n > 1 && n % 8 == 0; n /= 8) ++levels;
  if (k < 1 || n != 1)
    throw std::invalid_argument("bricks: " + std::to_string(k) +
                                " is not a power of eight (1, 8, 64, 512, ...): bricks are octree subtrees, "
                                "eight to a node");
  if (levels > octree.top_level())
    throw std::invalid_argument("bricks: " + std::to_string(k) + " bricks need an octree " + std::to_string(levels) +
                                " levels deep; this grid's has " + std::to_string(octree.top_level()));
  BrickSet b;
  b.level = octree.top_level() - levels;
  b.dims = octree.level_dims(b.level);
  for (int z = 0; z < b.dims[2]; ++z)
    for (int y = 0; y < b.dims[1]; ++y)
      for (int x = 0; x < b.dims[0]; ++x) b.nodes.push_back({x, y, z});
  return b;
}

std::vector<int> brick_order(const BrickSet& bricks, const Octree& octree, const Camera& camera) {
  std::vector<int> order;
  for (const auto& n : nodes_back_to_front(octree, camera, bricks.level)) order.push_back(bricks.index(n));
  return order;
}

std::vector<int> brick_positions(const BrickSet& bricks, const Octree& octree, const Camera& camera) {
  const std::vector<int> order = brick_order(bricks, octree, camera);
  std::vector<int> position(bricks.nodes.size(), 0);
  for (size_t i = 0; i < order.size(); ++i) position[size_t(order[i])] = int(i);
  return position;
}

BrickBox brick_box(const BrickSet& bricks, size_t b, const Grid& grid) {
  const int side = 1 << bricks.level;
  BrickBox box;
  for (int a = 0; a < 3; ++a) {
    box.lo[size_t(a)] = bricks.nodes[b][size_t(a)] * side;
    box.hi[size_t(a)] = std::min((bricks.nodes[b][size_t(a)] + 1) * side, grid.dim(a));
  }
  return box;
}

uint64_t brick_cost(uint64_t points, const BrickBox& box, const Grid& grid, const Camera& camera) {
  const glm::dvec3 mid =
      0.5 * (grid.position(box.lo[0], box.lo[1], box.lo[2]) + grid.position(box.hi[0] - 1, box.hi[1] - 1, box.hi[2] - 1));
  const double ppw = camera.in_front(mid) ? camera.pixels_per_world_unit(mid) : 0.0;
  return uint64_t(double(points) * (1.0 + ppw * ppw));
}

std::vector<std::vector<uint32_t>> split_by_brick(const BrickSet& bricks, const Grid& grid,
                                                  std::span<const uint32_t> order) {
  std::vector<std::vector<uint32_t>> out(bricks.nodes.size());
  const uint32_t nx = uint32_t(grid.dim(0)), ny = uint32_t(grid.dim(1));
  for (const uint32_t p : order)
    out[size_t(bricks.brick_of(int(p % nx), int(p / nx % ny), int(p / (nx * ny))))].push_back(p);
  return out;
}

std::vector<int> assign_bricks(std::span<const uint64_t> cost, int ranks) {
  std::vector<int> by_cost(cost.size());
  for (size_t b = 0; b < cost.size(); ++b) by_cost[b] = int(b);
  std::stable_sort(by_cost.begin(), by_cost.end(), [&](int a, int b) { return cost[size_t(a)] > cost[size_t(b)]; });
  std::vector<uint64_t> load(size_t(ranks), 0);
  std::vector<int> owner(cost.size(), 0);
  for (const int b : by_cost) {
    const int r = int(std::min_element(load.begin(), load.end()) - load.begin());  // the first least loaded
    owner[size_t(b)] = r;
    load[size_t(r)] += cost[size_t(b)];
  }
  return owner;
}

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

PixelRect drawn_rect(const DrawList& dl) {
  float lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  auto take = [&](float x, float y) {
    lo_x = std::min(lo_x, x), lo_y = std::min(lo_y, y);
    hi_x = std::max(hi_x, x), hi_y = std::max(hi_y, y);
  };
  for (const Vertex& v : dl.vertices()) take(v.x, v.y);
  for (const LineVertex& v : dl.line_vertices()) take(v.x, v.y);
  if (!(lo_x <= hi_x) || !(lo_y <= hi_y)) return {};
  // Wide and smooth lines and points reach half their width past their
  // vertices; a pixel more covers the rounding of the sample positions.
  float reach = 1;
  for (const PipelineState& s : dl.states()) reach = std::max({reach, 0.5f * s.line_width + 1, 0.5f * s.point_size + 1});
  auto clamp_to = [](double v, int hi) { return int(std::clamp(v, 0.0, double(hi))); };
  return {clamp_to(std::floor(double(lo_x) - reach), dl.width()), clamp_to(std::floor(double(lo_y) - reach), dl.height()),
          clamp_to(std::ceil(double(hi_x) + reach) + 1, dl.width()),
          clamp_to(std::ceil(double(hi_y) + reach) + 1, dl.height())};
}

namespace {

bool reads_destination(BlendFactor f) {
  switch (f) {
    case BlendFactor::DstColor:
    case BlendFactor::OneMinusDstColor:
    case BlendFactor::DstAlpha:
    case BlendFactor::OneMinusDstAlpha:
    case BlendFactor::SrcAlphaSaturate:  // min(As, 1 - Ad)
      return true;
    default:
      return false;
  }
}

void copy_rect(const Framebuffer& fb, const PixelRect& r, std::vector<float>& out) {
  out.resize(4 * r.pixels());
  const size_t w = size_t(fb.width());
  float* o = out.data();
  for (int k = 0; k < 4; ++k) {
    const float* plane = fb.plane_f32(k);
    for (int y = r.y0; y < r.y1; ++y) o = std::copy_n(plane + size_t(y) * w + size_t(r.x0), size_t(r.width()), o);
  }
}

// The rectangle of fb: every colour channel set to `value`, the depth
// copied from base.
void prepare_rect(Framebuffer& fb, const Framebuffer& base, const PixelRect& r, float value) {
  const size_t w = size_t(fb.width());
  for (int y = r.y0; y < r.y1; ++y) {
    const size_t at = size_t(y) * w + size_t(r.x0);
    for (int k = 0; k < 4; ++k) std::fill_n(fb.plane_f32(k) + at, size_t(r.width()), value);
    std::copy_n(base.depth_data() + at, size_t(r.width()), fb.depth_data() + at);
  }
}

}  // namespace

Layer render_layer(int brick, DrawList& dl, const Framebuffer& base, Framebuffer& scratch, const RasterOptions& options) {
  for (const PipelineState& s : dl.states()) {
    if (s.blend_enable && (reads_destination(s.blend_src) || reads_destination(s.blend_dst)))
      throw std::invalid_argument(std::string("bricks: a blend factor that reads the destination (") +
                                  to_string(reads_destination(s.blend_src) ? s.blend_src : s.blend_dst) +
                                  ") cannot be drawn into a brick's layer");
    if (s.depth_test && s.depth_write)
      throw std::invalid_argument("bricks: a brick's primitives write depth, which the other bricks would need to see");
  }
  Layer layer;
  layer.brick = brick;
  layer.rect = drawn_rect(dl);
  if (layer.rect.empty()) return layer;
  if (scratch.format() != ColorFormat::Float32 || scratch.width() != base.width() || scratch.height() != base.height())
    scratch = Framebuffer(base.width(), base.height(), ColorFormat::Float32);
  // Only the rectangle is prepared and read: nothing is drawn outside it.
  // add: the brick over transparent black.
  prepare_rect(scratch, base, layer.rect, 0.0f);
  rasterize(dl, scratch, options);
  copy_rect(scratch, layer.rect, layer.add);
  // keep: over white, with nothing of the source: result = d * dst, fragment
  // by fragment. An unblended state replaces the destination: d = ZERO.
  for (PipelineState& s : dl.mutable_states()) {
    if (!s.blend_enable) s.blend_dst = BlendFactor::Zero;
    s.blend_enable = true;
    s.blend_src = BlendFactor::Zero;
  }
  prepare_rect(scratch, base, layer.rect, 1.0f);
  rasterize(dl, scratch, options);
  copy_rect(scratch, layer.rect, layer.keep);
  return layer;
}

void fold_layers(Framebuffer& fb, std::span<const Layer* const> back_to_front, int y0, int y1) {
  if (fb.format() != ColorFormat::Float32) throw std::invalid_argument("fold_layers: the framebuffer must be Float32");
  const size_t w = size_t(fb.width());
  const PixelRect rows{0, y0, fb.width(), y1};
  for (const Layer* l : back_to_front) {
    const PixelRect r = intersect(l->rect, rows);
    if (r.empty()) continue;
    const size_t lw = size_t(l->rect.width()), plane = l->rect.pixels();
    for (int k = 0; k < 4; ++k) {
      float* dst = fb.plane_f32(k);
      const float* add = l->add.data() + size_t(k) * plane;
      const float* keep = l->keep.data() + size_t(k) * plane;
      for (int y = r.y0; y < r.y1; ++y) {
        const size_t lrow = size_t(y - l->rect.y0) * lw + size_t(r.x0 - l->rect.x0);
        float* d = dst + size_t(y) * w + size_t(r.x0);
        for (int x = 0; x < r.width(); ++x) d[x] = add[lrow + size_t(x)] + keep[lrow + size_t(x)] * d[x];
      }
    }
  }
}

}  // namespace refsplat
