// render_bricked_windows(): each rank reads, prepares and draws only its
// bricks (cluster/bricked_frame.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "cluster/bricked_frame.h"
#include "cluster/bricks.h"
#include "cluster/composite_p.h"
#include "io/scene_volume.h"
#include "volume/traversal.h"

namespace refsplat {

using namespace cluster_detail;

namespace {

// The box grown by n nodes on each side, within the grid; a periodic axis
// is taken whole, so that its window keeps the seam's neighbours.
BrickBox grown(const BrickBox& b, int n, const Grid& g) {
  BrickBox r = b;
  for (int a = 0; a < 3; ++a) {
    r.lo[size_t(a)] = g.period(a) > 0 ? 0 : std::max(0, b.lo[size_t(a)] - n);
    r.hi[size_t(a)] = g.period(a) > 0 ? g.dim(a) : std::min(g.dim(a), b.hi[size_t(a)] + n);
  }
  return r;
}

// A box of the whole grid in the indices of a window that holds it.
BrickBox within(const BrickBox& b, const Grid& window) {
  BrickBox r = b;
  for (int a = 0; a < 3; ++a) {
    r.lo[size_t(a)] -= window.offset()[size_t(a)];
    r.hi[size_t(a)] -= window.offset()[size_t(a)];
  }
  return r;
}

// Field summaries as bytes: name, kind, range, magnitude.
Bytes pack(const FieldSummaries& s) {
  Bytes out;
  auto put = [&](const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    out.insert(out.end(), b, b + n);
  };
  for (const auto& [name, f] : s) {
    const uint32_t len = uint32_t(name.size());
    const uint8_t kind = f.kind == FieldKind::Vector, has = f.range.has_value();
    const float r[2] = {has ? f.range->first : 0.0f, has ? f.range->second : 0.0f};
    put(&len, 4);
    put(name.data(), len);
    put(&kind, 1);
    put(&has, 1);
    put(r, 8);
    put(&f.largest_magnitude, 8);
  }
  return out;
}

void unpack_into(FieldSummaries& into, const Bytes& b) {
  size_t at = 0;
  auto get = [&](void* p, size_t n) {
    if (b.size() - at < n) throw std::runtime_error("bricks: a truncated field summary from another rank");
    std::memcpy(p, b.data() + at, n);
    at += n;
  };
  while (at < b.size()) {
    uint32_t len;
    get(&len, 4);
    if (len > b.size() - at) throw std::runtime_error("bricks: a truncated field summary from another rank");
    std::string name(reinterpret_cast<const char*>(b.data() + at), len);
    at += len;
    uint8_t kind, has;
    float r[2];
    FieldSummary f;
    get(&kind, 1);
    get(&has, 1);
    get(r, 8);
    get(&f.largest_magnitude, 8);
    f.kind = kind ? FieldKind::Vector : FieldKind::Scalar;
    if (has) f.range = std::make_pair(r[0], r[1]);
    const auto it = into.find(name);
    if (it == into.end())
      into.emplace(std::move(name), f);
    else
      it->second = merged(it->second, f);
  }
}

// Every rank's summaries merged, on every rank: each sends its own to all.
FieldSummaries all_merged(const FieldSummaries& mine, Comm& comm) {
  const Bytes b = pack(mine);
  std::vector<Bytes> send(size_t(comm.size()), b);
  send[size_t(comm.rank())].clear();
  const std::vector<Bytes> got = comm.exchange(send);
  FieldSummaries all = mine;
  for (int r = 0; r < comm.size(); ++r)
    if (r != comm.rank()) unpack_into(all, got[size_t(r)]);
  return all;
}

// A brick's window, read and prepared: the scene's derived fields made
// where their neighbours are, then cut to the brick and its ghost nodes.
struct BrickWindow {
  size_t brick;
  BrickBox box;  // the brick, in the whole grid's nodes
  Volume volume;
};

}  // namespace

int brick_ghost_nodes(const Scene& scene) {
  int reach = 0;
  if (scene.technique == Technique::HairSplats) {
    const glm::dvec3& j = scene.hairs.jitter;
    reach = int(std::ceil(scene.hairs.splat_size * std::max({j.x, j.y, j.z})));
  }
  return reach;
}

std::optional<Framebuffer> render_bricked_windows(const Scene& scene_in, int frame, int bricks, Comm& comm,
                                                  const RasterOptions& options, BrickedReport* report) {
  const int me = comm.rank(), ranks = comm.size();
  Scene scene = scene_in;
  RankReport mine;
  std::string error;
  std::optional<SceneVolumeWindows> source;
  std::shared_ptr<const Grid> grid;  // the whole drawn grid
  std::optional<Octree> octree;
  BrickSet set;
  std::optional<Camera> cam;
  std::optional<std::pair<float, float>> heights;
  std::vector<BrickWindow> windows;
  FieldSummaries summaries;
  std::vector<std::string> warnings;
  const auto t0 = Clock::now();
  try {
    if (scene_isosurface(scene))
      throw std::invalid_argument("an isosurface needs the whole volume's field: a rank cannot draw it from its bricks");
    source.emplace(scene);
    grid = source->drawn_grid();
    const Grid& g = *grid;
    // The octree of the whole grid keeps no ranges: it gives the bricks and
    // their order, the windows the data.
    octree.emplace(g, std::vector<const Field*>{}, scene.threads);
    set = make_bricks(*octree, bricks);
    heights = source->heights();
    cam.emplace(scene_camera(scene, g, heights, frame));
    // A brick's cost: its nodes, as its selected points are not known
    // before reading (render_bricked() counts those).
    std::vector<uint64_t> cost;
    for (size_t b = 0; b < set.nodes.size(); ++b) {
      const BrickBox box = brick_box(set, b, g);
      cost.push_back(brick_cost(box.points(), box, g, *cam));
    }
    const std::vector<int> owner = assign_bricks(cost, ranks);
    const int ghost = brick_ghost_nodes(scene);
    for (size_t b = 0; b < set.nodes.size(); ++b) {
      if (owner[b] != me) continue;
      const BrickBox box = brick_box(set, b, g);
      const BrickBox read = grown(box, ghost + 1, g), kept = grown(box, ghost, g);
      // One node beyond the ghost nodes, for their gradients.
      std::vector<std::string> said;
      Volume v = source->window(read.lo, read.hi, &said);
      for (const std::string& w : said)
        if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
      mine.held_points += read.points();
      add_scene_fields(scene, v);
      const BrickBox k = within(kept, v.grid());
      Volume w = window_of(v, k.lo, k.hi);
      // What the frame takes from the whole volume: the brick's part.
      const BrickBox in = within(box, w.grid());
      for (const Field& f : w.fields()) {
        const FieldSummary s = summarize(f, w.grid(), in.lo, in.hi);
        const auto it = summaries.find(f.name);
        if (it == summaries.end())
          summaries.emplace(f.name, s);
        else
          it->second = merged(it->second, s);
      }
      windows.push_back(BrickWindow{b, box, std::move(w)});
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  source.reset();  // a procedural field made whole, once: only the windows stay
  mine.read_seconds = seconds_since(t0);
  agree(comm, error);

  // Each window's renderer draws its brick's points in the whole order.
  DrawnBricks drawn{{}, {}, Framebuffer(scene.width, scene.height, ColorFormat::Float32), {}};
  const auto t_draw = Clock::now();
  try {
    summaries = all_merged(summaries, comm);  // every rank reaches this exchange
    drawn.position = brick_positions(set, *octree, *cam);
    rasterize(scene_planes_draw_list(scene, *grid, heights, frame), drawn.base, options);
    Framebuffer scratch(scene.width, scene.height, ColorFormat::Float32);
    for (BrickWindow& bw : windows) {
      const SceneRenderer sr(scene, std::move(bw.volume), WholeVolume{grid, summaries, heights});
      const std::vector<uint32_t> order = back_to_front_in_node(*octree, sr.volume().grid(), *cam, sr.selection(),
                                                                scene.order, set.level, set.nodes[bw.brick], scene.threads);
      if (order.empty()) continue;
      DrawList dl = sr.splat_draw_list(frame, order);
      drawn.layers.push_back(render_layer(int(bw.brick), dl, drawn.base, scratch, options));
      ++mine.bricks;
      mine.splat_points += order.size();
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  windows.clear();
  const auto t_drawn = Clock::now();
  mine.render_seconds = mine.read_seconds + std::chrono::duration<double>(t_drawn - t_draw).count();
  agree(comm, error);
  mine.wait_seconds = seconds_since(t_drawn);
  drawn.report = mine;
  std::optional<Framebuffer> image = composite_bricks(drawn, scene.framebuffer, comm, report);
  if (report && image) report->warnings = std::move(warnings);
  return image;
}

}  // namespace refsplat
