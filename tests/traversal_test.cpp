// The octree: node ids, and its back-to-front traversal as a visibility
// order for the cells, checked by brute force along viewing rays; selection
// with subtree skipping against a per-point filter; the depth-sorted order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "test_util.h"
#include "volume/derived.h"
#include "volume/procedural.h"
#include "volume/traversal.h"

#include <glm/geometric.hpp>

using namespace refsplat;

namespace {

Grid random_grid(test::Rng& rng) {
  std::array<int, 3> d{1 + rng.index(9), 1 + rng.index(9), 1 + rng.index(9)};
  if (rng.coin()) return Grid::regular(d, {rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)},
                                       {rng.range(0.2f, 1.5f) * (rng.coin(0.8) ? 1 : -1), rng.range(0.2f, 1.5f),
                                        rng.range(0.2f, 1.5f) * (rng.coin(0.8) ? 1 : -1)});
  std::array<std::vector<double>, 3> c;
  for (int a = 0; a < 3; ++a) {
    double v = rng.range(-2, 0);
    const bool dec = rng.coin(0.3);
    for (int n = 0; n < d[a]; ++n) {
      c[a].push_back(dec ? -v : v);
      v += rng.range(0.1f, 1.2f);
    }
  }
  return Grid::rectilinear(c[0], c[1], c[2]);
}

// Entry and exit of a ray with a box (slab method); false when it misses.
bool ray_box(glm::dvec3 o, glm::dvec3 d, glm::dvec3 lo, glm::dvec3 hi, double& t0, double& t1) {
  t0 = -1e300;
  t1 = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double u = (lo[a] - o[a]) / d[a], v = (hi[a] - o[a]) / d[a];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return t1 > t0;
}

TEST(Octree, NodeIdsAreUniqueAndStable) {
  const Grid g = Grid::regular({13, 7, 5});
  const Octree a(g), b(g, {}, 1);
  std::set<uint64_t> ids;
  size_t nodes = 0;
  for (int level = 0; level <= a.top_level(); ++level) {
    const auto& d = a.level_dims(level);
    EXPECT_EQ(d, b.level_dims(level));
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x) {
          ids.insert(Octree::node_id(level, x, y, z));
          ++nodes;
        }
  }
  EXPECT_EQ(ids.size(), nodes);
  EXPECT_EQ(a.top_level(), 4);  // 13 points need 4 halvings
  // A point's id does not depend on the grid it sits in.
  EXPECT_EQ(Octree::point_id(3, 2, 1), Octree::node_id(0, 3, 2, 1));
  EXPECT_EQ(Octree::point_id(1, 0, 0), 1u);
  EXPECT_EQ(Octree::point_id(0, 1, 0), 2u);
  EXPECT_EQ(Octree::point_id(0, 0, 1), 4u);
}

TEST(Octree, RangesAndMemory) {
  const Volume v = tornado_volume(20);
  const Field& m = v.field("magnitude");
  const Octree o(v.grid(), {&m});
  const float* root = o.range(0, o.top_level(), 0, 0, 0);
  const auto r = value_range(m);
  EXPECT_EQ(root[0], r->first);
  EXPECT_EQ(root[1], r->second);
  EXPECT_LT(double(o.memory_bytes()) / double(v.grid().point_count()), 2.0);
}

TEST(Traversal, OctreeOrderIsAVisibilityOrderForTheCells) {
  test::Rng rng{77};
  int rays_checked = 0, pairs_checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Grid g = random_grid(rng);
    const Octree o(g);
    const glm::dvec3 lo = g.lower(), hi = g.upper(), c = 0.5 * (lo + hi);
    const double radius = glm::length(hi - lo);
    const bool persp = rng.coin();
    const bool inside = persp && rng.coin(0.4);
    glm::dvec3 eye;
    if (inside) {
      eye = lo + glm::dvec3(rng.uniform(), rng.uniform(), rng.uniform()) * (hi - lo);
    } else {
      glm::dvec3 dir(rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1));
      if (glm::length(dir) < 0.1) dir = {1, 0.3, 0.2};
      eye = c + glm::normalize(dir) * radius * double(rng.range(1.2f, 3.0f));
    }
    glm::dvec3 target = inside ? eye + glm::dvec3(rng.range(-1, 1), rng.range(-1, 1), 0.7) : c;
    Camera cam(eye, target, {0.1, 1, 0.2}, persp ? Projection::Perspective : Projection::Orthographic, 64, 64);
    const std::vector<uint32_t> order = back_to_front(o, cam, Selection{}, DrawOrder::Octree, 1 + rng.index(2));
    ASSERT_EQ(order.size(), g.point_count());
    std::vector<size_t> pos(g.point_count());
    for (size_t n = 0; n < order.size(); ++n) pos[order[n]] = n;
    for (int r = 0; r < 40; ++r) {
      // Rays through a random point of the volume: from the eye in
      // perspective, along the view direction in orthographic views.
      const glm::dvec3 through = lo + glm::dvec3(rng.uniform(), rng.uniform(), rng.uniform()) * (hi - lo);
      glm::dvec3 origin, d;
      if (persp) {
        origin = eye;
        d = glm::normalize(through - eye);
      } else {
        d = cam.direction();
        origin = through - 4 * radius * d;
      }
      std::vector<std::pair<double, size_t>> hits;
      for (int k = 0; k < g.dim(2); ++k)
        for (int j = 0; j < g.dim(1); ++j)
          for (int i = 0; i < g.dim(0); ++i) {
            const glm::dvec3 blo(g.cell(0, i)[0], g.cell(1, j)[0], g.cell(2, k)[0]);
            const glm::dvec3 bhi(g.cell(0, i)[1], g.cell(1, j)[1], g.cell(2, k)[1]);
            double t0, t1;
            if (!ray_box(origin, d, blo, bhi, t0, t1)) continue;
            if (persp && t1 <= 0) continue;  // behind the eye
            hits.push_back({std::max(t0, 0.0), g.index(i, j, k)});
          }
      std::sort(hits.begin(), hits.end());
      for (size_t h = 1; h < hits.size(); ++h) {
        // The nearer cell (earlier on the ray) must be drawn later.
        EXPECT_GT(pos[hits[h - 1].second], pos[hits[h].second])
            << "trial " << trial << (persp ? " perspective" : " orthographic") << (inside ? " (eye inside)" : "");
        ++pairs_checked;
      }
      ++rays_checked;
    }
  }
  std::printf("[ visibility order: %d rays, %d cell pairs checked ]\n", rays_checked, pairs_checked);
  EXPECT_GT(pairs_checked, 10000);
}

TEST(Traversal, SelectionSkipsSubtreesWithoutChangingTheResult) {
  const Volume v = tornado_volume(23);
  const Field& m = v.field("magnitude");
  const Field& vel = v.field("velocity");
  const Field g = magnitude(gradient(v.grid(), m));
  const Octree ranged(v.grid(), {&m, &g}), plain(v.grid());
  Camera cam({2, 1.5, 3}, {0.5, 0.5, 0.5}, {0, 1, 0}, Projection::Perspective, 64, 64);
  const auto check = [&](const Selection& sel, const char* what) {
    const std::vector<uint32_t> a = back_to_front(ranged, cam, sel), b = back_to_front(plain, cam, sel);
    EXPECT_EQ(a, b) << what;
    size_t brute = 0;
    for (int k = 0; k < 23; ++k)
      for (int j = 0; j < 23; ++j)
        for (int i = 0; i < 23; ++i) brute += sel.accepts(v.grid(), v.grid().index(i, j, k), i, j, k);
    EXPECT_EQ(a.size(), brute) << what;
    return a.size();
  };
  Selection range;
  range.require(vel).value_range(m, 0.15f, 0.25f);
  const size_t n_range = check(range, "value range");
  Selection band;
  band.contour_band(m, g, 0.2f, 0.02f);
  const size_t n_band = check(band, "contour band");
  Selection stride;
  stride.stride(3);
  EXPECT_EQ(check(stride, "stride"), 8u * 8u * 8u);
  Selection both;
  both.value_range(m, 0.1f, 0.9f).stride(2);
  check(both, "range and stride");
  EXPECT_GT(n_range, 100u);
  EXPECT_GT(n_band, 50u);
  EXPECT_LT(n_band, n_range);
}

TEST(Traversal, MissingPointsAreNeverSelected) {
  Volume v(Grid::regular({4, 4, 4}));
  std::vector<float> f(64, 1.0f);
  f[5] = NAN;
  f[17] = -1;
  const Field& s = v.add_scalar("s", f, -1.0f);
  const Octree o(v.grid(), {&s});
  Camera cam({5, 5, 5}, {1.5, 1.5, 1.5}, {0, 1, 0}, Projection::Orthographic, 32, 32);
  Selection sel;
  sel.require(s);
  const auto out = back_to_front(o, cam, sel);
  EXPECT_EQ(out.size(), 62u);
  EXPECT_EQ(std::count(out.begin(), out.end(), 5u), 0);
  EXPECT_EQ(std::count(out.begin(), out.end(), 17u), 0);
}

TEST(Traversal, ResultDoesNotDependOnThreads) {
  const Volume v = tornado_volume(40);
  const Field& m = v.field("magnitude");
  const Octree o(v.grid(), {&m});
  Camera cam({-1, 2, 2.5}, {0.5, 0.5, 0.5}, {0, 0, 1}, Projection::Perspective, 64, 64);
  Selection sel;
  sel.value_range(m, 0.2f, 1.0f);
  for (DrawOrder order : {DrawOrder::Octree, DrawOrder::DepthSorted}) {
    const auto a = back_to_front(o, cam, sel, order, 1);
    EXPECT_EQ(a, back_to_front(o, cam, sel, order, 2));
    EXPECT_EQ(a, back_to_front(o, cam, sel, order, 8));
  }
}

// How often each order draws an overlapping pair of splats nearer-first
// (the thesis's "popping", 3.6 and 5.4): splats of radius 1.56 grid units
// overlap when their centres are closer than 3.12 units on screen.
TEST(Traversal, OverlappingPairsDrawnNearerFirst) {
  const Volume v = tornado_volume(14);
  const Grid& g = v.grid();
  const double h = 1.0 / 13, reach = 2 * 1.56 * h;
  const Octree o(g);
  const glm::dvec3 eyes[] = {{3, 0.5, 0.5}, {2.2, 1.7, 2.9}, {-1.1, 2.5, -0.7}};
  for (const glm::dvec3& eye : eyes) {
    for (Projection proj : {Projection::Orthographic, Projection::Perspective}) {
      Camera cam(eye, {0.5, 0.5, 0.5}, {0, 1, 0.1}, proj, 256, 256);
      size_t overlapping = 0, inverted[2] = {0, 0};
      for (int which = 0; which < 2; ++which) {
        const auto order = back_to_front(o, cam, Selection{}, which == 0 ? DrawOrder::Octree : DrawOrder::DepthSorted);
        std::vector<glm::dvec3> p(order.size());
        std::vector<double> depth(order.size());
        for (size_t n = 0; n < order.size(); ++n) {
          const uint32_t q = order[n];
          p[n] = g.position(int(q % 14), int(q / 14 % 14), int(q / 196));
          depth[n] = cam.sort_depth(p[n]);
        }
        for (size_t a = 0; a < p.size(); ++a)
          for (size_t b = a + 1; b < p.size(); ++b) {
            // Distance across the line of sight between the two centres.
            const glm::dvec3 d = p[b] - p[a];
            const glm::dvec3 los = proj == Projection::Orthographic ? cam.direction() : glm::normalize(p[a] - eye);
            const double across = glm::length(d - glm::dot(d, los) * los);
            if (across >= reach) continue;
            if (which == 0) ++overlapping;
            if (depth[a] < depth[b]) ++inverted[which];  // a drawn first but nearer
          }
      }
      std::printf("[ eye (%.1f %.1f %.1f) %s: %zu overlapping pairs, drawn nearer-first: octree %.2f%%, sorted %.2f%% ]\n",
                  eye.x, eye.y, eye.z, proj == Projection::Orthographic ? "ortho" : "persp", overlapping,
                  100.0 * double(inverted[0]) / double(overlapping), 100.0 * double(inverted[1]) / double(overlapping));
      EXPECT_EQ(inverted[1], 0u);  // sorted by centre depth: never
      // An axis-aligned orthographic view ties the octree's children on two
      // axes; the walk then orders their columns, so it too never does (the
      // seam fix; it was 14 % here before). Elsewhere the cell order cannot
      // avoid it.
      const bool axis_aligned = proj == Projection::Orthographic && eye.y == 0.5 && eye.z == 0.5;
      if (axis_aligned)
        EXPECT_EQ(inverted[0], 0u);
      else
        EXPECT_GT(inverted[0], 0u);
    }
  }
}

}  // namespace
