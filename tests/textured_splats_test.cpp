// Textured Splats: the icon tables, orientation of the icons on screen,
// time dynamics (loops close), thread and frame-order independence, golden
// hashes per technique.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>

#include <glm/geometric.hpp>

#include "io/image_hash.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"
#include "splat/techniques.h"
#include "test_util.h"

using namespace refsplat;

namespace {

TEST(IconTable, OpacityCoversTheFootprintAndPhasesAreCyclicShifts) {
  const Kernel k(KernelKind::CrawfisMax);
  IconTableParams spec;
  const IconTable t(k, spec, IconTextureKind::IconsAndFootprint);
  const int n = spec.resolution, shift = n / spec.phases;
  for (int r = 0; r < spec.foreshortening; ++r)
    for (int p = 0; p < spec.phases; ++p) {
      const auto& A = t.opacity(r, p);
      const auto& I = t.intensity(r, p);
      for (size_t i = 0; i < A.size(); ++i) {
        EXPECT_GE(A[i], t.footprint()[i]);  // opacity = max(footprint, icons)
        EXPECT_GE(A[i], I[i]);
      }
      // The next phase is this one shifted by n / phases texels along +u.
      const auto& next = t.intensity(r, p + 1);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) EXPECT_EQ(next[size_t(j) * n + (i + shift) % n], I[size_t(j) * n + i]);
    }
  EXPECT_TRUE(t.texture(3, spec.phases) == t.texture(3, 0));  // phase 16 is phase 0
  EXPECT_FALSE(t.texture(3, 1) == t.texture(3, 0));
}

TEST(IconTable, IconsWrapInUVanishAtTheVEdgesAndGrowAlongTheRows) {
  const Kernel k(KernelKind::CrawfisMax);
  IconTableParams spec;
  spec.icons = 12;
  const IconTable t(k, spec, IconTextureKind::IconsOnly);
  const int n = spec.resolution;
  float peak = 0;
  double previous = -1, first = 0;
  for (int r = 0; r < spec.foreshortening; ++r) {
    const auto& I = t.intensity(r, 0);
    double sum = 0;
    for (float v : I) {
      sum += v;
      peak = std::max(peak, v);
    }
    EXPECT_GE(sum, previous) << "row " << r;  // longer icons, more ink
    if (r == 0) first = sum;
    previous = sum;
  }
  EXPECT_GT(previous, 1.5 * first);
  const auto& I = t.intensity(spec.foreshortening - 1, 0);
  for (int i = 0; i < n; ++i) {
    EXPECT_LT(I[size_t(i)], 0.05f * peak);                     // v = 0 edge
    EXPECT_LT(I[size_t(n - 1) * n + size_t(i)], 0.05f * peak);  // v = 1 edge
  }
  // Wrapping: the icon ink that leaves the u = 1 edge enters at u = 0, so the
  // two edge columns carry ink in the same rows somewhere (a cylinder).
  bool across = false;
  for (int ph = 0; ph < spec.phases && !across; ++ph) {
    const auto& J = t.intensity(spec.foreshortening - 1, ph);
    for (int j = 0; j < n; ++j)
      if (J[size_t(j) * n] > 0.2f * peak && J[size_t(j) * n + n - 1] > 0.2f * peak) across = true;
  }
  EXPECT_TRUE(across);
}

TEST(TexturedSplats, LoopsClose) {
  for (int loop : {16, 32}) {
    for (double speed : {1.0 / 16, 3.0 / 32}) {
      for (uint64_t id : {0ull, 77ull, 123456ull}) {
        EXPECT_EQ(icon_phase(id, loop, speed, 16, loop, 1), icon_phase(id, 0, speed, 16, loop, 1));
        EXPECT_EQ(icon_phase(id, 2 * loop + 3, speed, 16, loop, 1), icon_phase(id, 3, speed, 16, loop, 1));
      }
    }
  }
  // The default speed steps one table column per frame.
  EXPECT_EQ((icon_phase(5, 1, 1.0 / 16, 16, 16, 1) - icon_phase(5, 0, 1.0 / 16, 16, 16, 1) + 16) % 16, 1);
  // Start phases are random per splat (not all equal).
  std::set<int> starts;
  for (uint64_t id = 0; id < 64; ++id) starts.insert(icon_phase(id, 0, 1.0 / 16, 16, 16, 1));
  EXPECT_GT(starts.size(), 8u);
}

Scene textured_scene(TexturedTechnique t) {
  Scene s = example_scene("tornado-vands");
  s.size = 16;
  s.width = s.height = 96;
  s.textured.technique = t;
  s.threads = 1;
  if (t != TexturedTechnique::VandS) s.icon_color_by.clear();
  if (t == TexturedTechnique::VecCloud) s.scalar = "magnitude";
  return s;
}

TEST(TexturedSplats, SixteenFrameLoopClosesBitForBit) {
  const Scene vands = textured_scene(TexturedTechnique::VandS);
  const SceneRenderer r(vands, load_scene_volume(vands));
  const Framebuffer f0 = r.render(0, RasterOptions{});
  const Framebuffer f1 = r.render(1, RasterOptions{});
  const Framebuffer f16 = r.render(16, RasterOptions{});
  EXPECT_TRUE(test::same_pixels(f0, f16));
  EXPECT_FALSE(test::same_pixels(f0, f1));
}

TEST(TexturedSplats, IconsFollowTheProjectedVector) {
  // A uniform field in the image plane: the texture's +u edge of every quad
  // must point along the projected vector, for both projections.
  const int n = 5;
  Volume v(Grid::regular({n, n, n}));
  const glm::vec3 dir = glm::normalize(glm::vec3(0.8f, 0.5f, 0.0f));
  std::vector<float> xyz;
  for (int p = 0; p < n * n * n; ++p) xyz.insert(xyz.end(), {dir.x, dir.y, dir.z});
  const Field& f = v.add_vector("v", xyz);
  const Kernel k(KernelKind::CrawfisMax);
  IconTableParams spec;
  spec.foreshortening = 3;
  spec.phases = 4;
  const IconTable table(k, spec, IconTextureKind::IconsOnly);
  for (Projection proj : {Projection::Orthographic, Projection::Perspective}) {
    Camera cam({2, 2, 12}, {2, 2, 2}, {0, 1, 0}, proj, 200, 200);
    cam.set_ortho_height(8).set_clip_planes(1, 30);
    DrawList dl(200, 200);
    std::vector<uint32_t> ids;
    for (int r = 0; r < 3; ++r)
      for (int p = 0; p < 4; ++p) ids.push_back(dl.upload_texture(table.texture(r, p)));
    std::vector<uint32_t> order(size_t(n) * n * n);
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    TexturedSplatParams prm;
    prm.technique = TexturedTechnique::Vectors;
    emit_textured_splats(dl, SplatPoints(v.grid(), order), f, cam, prm, {}, table, ids, 0);
    const auto& vs = dl.vertices();
    ASSERT_EQ(vs.size(), 4 * order.size());
    double worst = 0;
    for (size_t q = 0; q < order.size(); ++q) {
      // The quad's centre line along +u (s: 0 -> 1): from the middle of the
      // s = 0 edge to the middle of the s = 1 edge.
      const Vertex* qv = &vs[4 * q];
      const glm::dvec2 a(0.5 * (qv[0].x + qv[3].x), 0.5 * (qv[0].y + qv[3].y));
      const glm::dvec2 b(0.5 * (qv[1].x + qv[2].x), 0.5 * (qv[1].y + qv[2].y));
      const glm::dvec3 c = v.grid().position(int(q % n), int(q / n % n), int(q / (n * n)));
      const WindowPoint p0 = cam.to_window(c), p1 = cam.to_window(c + 0.01 * glm::dvec3(dir));
      const double want = std::atan2(p1.y - p0.y, p1.x - p0.x), got = std::atan2(b.y - a.y, b.x - a.x);
      double d = std::fabs(want - got);
      d = std::min(d, 2 * M_PI - d);
      worst = std::max(worst, d * 180 / M_PI);
    }
    EXPECT_LT(worst, 2.0) << (proj == Projection::Orthographic ? "orthographic" : "perspective");
    std::printf("[ icon direction vs projected vector: worst %.3f degrees (%s) ]\n", worst,
                proj == Projection::Orthographic ? "orthographic" : "perspective");
  }
}

TEST(TexturedSplats, ThreadsFrameOrderAndGolden) {
  const std::pair<TexturedTechnique, const char*> cases[] = {{TexturedTechnique::Vectors, "a0980a79523c7b0c"},
                                                             {TexturedTechnique::VecCloud, "08da0c893abced63"},
                                                             {TexturedTechnique::VandS, "81a7cb2b76bca42d"}};
  for (const auto& [tech, golden] : cases) {
    Scene s = textured_scene(tech);
    const SceneRenderer one(s, load_scene_volume(s));
    const Framebuffer a = one.render(3, RasterOptions{});
    s.threads = 2;
    RasterOptions two;
    two.threads = 2;
    const SceneRenderer par(s, load_scene_volume(s));
    const Framebuffer b = par.render(3, two);
    EXPECT_TRUE(test::same_pixels(a, b));
    // Frames rendered concurrently on other threads equal frames in sequence.
    Framebuffer c(1, 1), d(1, 1);
    std::thread t1([&] { c = par.render(3, two); });
    std::thread t2([&] { d = par.render(5, two); });
    t1.join();
    t2.join();
    EXPECT_TRUE(test::same_pixels(a, c));
    EXPECT_TRUE(test::same_pixels(one.render(5, RasterOptions{}), d));
    EXPECT_EQ(hex64(hash_framebuffer(a)), golden);
  }
}

}  // namespace
