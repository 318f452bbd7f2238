#include "cluster/bricked_frame.h"

#include <algorithm>
#include <stdexcept>

#include "cluster/bricks.h"
#include "cluster/composite_p.h"

namespace refsplat {

using namespace cluster_detail;

std::optional<Framebuffer> render_bricked(const SceneRenderer& renderer, int frame, int bricks, Comm& comm,
                                          const RasterOptions& options, BrickedReport* report) {
  const int me = comm.rank(), ranks = comm.size();
  const Scene& scene = renderer.scene();
  const int w = scene.width, h = scene.height;
  RankReport mine;
  std::vector<int> position;  // of each brick in the visibility order
  std::vector<Layer> layers;
  std::optional<Framebuffer> base;
  std::string error;
  auto t0 = Clock::now();
  try {
    const BrickSet set = make_bricks(renderer.octree(), bricks);
    const std::vector<uint32_t> order = renderer.draw_order(frame);
    const std::vector<std::vector<uint32_t>> points = split_by_brick(set, renderer.volume().grid(), order);
    const Camera cam = renderer.camera(frame);
    const Grid& grid = renderer.volume().grid();
    std::vector<uint64_t> cost;
    for (size_t b = 0; b < points.size(); ++b)
      cost.push_back(brick_cost(points[b].size(), brick_box(set, b, grid), grid, cam));
    const std::vector<int> owner = assign_bricks(cost, ranks);
    position = brick_positions(set, renderer.octree(), cam);
    // The opaque part, on every rank: its depth is what the splats test
    // against, its colour what the bands fold over.
    base.emplace(w, h, ColorFormat::Float32);
    rasterize(renderer.opaque_draw_list(frame), *base, options);
    Framebuffer scratch(w, h, ColorFormat::Float32);
    for (size_t b = 0; b < points.size(); ++b) {
      if (owner[b] != me || points[b].empty()) continue;
      DrawList dl = renderer.splat_draw_list(frame, points[b]);
      layers.push_back(render_layer(int(b), dl, *base, scratch, options));
      ++mine.bricks;
      mine.splat_points += points[b].size();
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  const auto t_drawn = Clock::now();
  mine.render_seconds = std::chrono::duration<double>(t_drawn - t0).count();
  agree(comm, error);
  // The agreement above ends when the slowest rank has drawn its bricks.
  mine.wait_seconds = seconds_since(t_drawn);
  DrawnBricks drawn{std::move(position), std::move(layers), std::move(*base), mine};
  return composite_bricks(drawn, scene.framebuffer, comm, report);
}

}  // namespace refsplat
