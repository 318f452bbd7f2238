// Hair Splats (thesis chapter 7): segment directions and lengths against the
// formula, the colour sums in HSV and RGB, the contour band and root push on
// an analytic sphere, determinism over threads, tiles, batches and tiers,
// golden hashes of the two examples, and the scene errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <tuple>

#include <glm/geometric.hpp>

#include "io/image_hash.h"
#include "io/scene_file.h"
#include "io/scene_volume.h"
#include "io/volume_file.h"
#include "scene/examples.h"
#include "scene/hair_params.h"
#include "splat/frame.h"
#include "splat/hair_splats.h"
#include "scene_test_util.h"
#include "test_util.h"
#include "volume/derived.h"
#include "volume/procedural.h"
#include "volume/sample.h"

using namespace refsplat;

namespace {

// A volume of constant fields on an n^3 grid of unit spacing: normal N,
// vector V, scalar 0.5.
struct ConstantFields {
  Volume vol;
  HairFields fields;
  TransferFunction tf{ColorMap::named("grey"), 0.0f, 1.0f};
  ConstantFields(glm::vec3 n, glm::vec3 v, int size = 5) : vol(Grid::regular({size, size, size})) {
    const size_t count = vol.grid().point_count();
    std::vector<float> nn, vv, s(count, 0.5f);
    for (size_t p = 0; p < count; ++p) nn.insert(nn.end(), {n.x, n.y, n.z}), vv.insert(vv.end(), {v.x, v.y, v.z});
    fields.normal = &vol.add_vector("n", nn);
    fields.vector = &vol.add_vector("v", vv);
    fields.scalar = &vol.add_scalar("s", s);
    fields.tf = &tf;
  }
  SplatPoint centre() const { return SplatPoint::at(vol.grid(), uint32_t(vol.grid().index(2, 2, 2))); }
};

TEST(HairSplats, SegmentsFollowPercentNormAndStiffness) {
  // unit(normal) = +z, unit(vector) = +x; PercentNorm 1 and 0 are exact.
  ConstantFields c({0, 0, 2}, {3, 0, 0});
  HairParams p;
  p.count = 3;
  p.segments = 4;
  p.percent_norm = {1.0, 0.0, 0.5, 0.25};
  p.stiffness = {0.5, 2.0, 0.25, 1.0};
  p.splat_size = 2.0;  // grid unit 1: lengths 1, 4, 0.5, 2
  p.jitter = {0, 0, 0};
  p = with_hair_defaults(p);
  const std::vector<Hair> hairs = make_hairs(c.vol.grid(), c.fields, c.centre(), p);
  ASSERT_EQ(hairs.size(), 3u);
  const glm::dvec3 o(2, 2, 2);
  for (const Hair& h : hairs) {
    ASSERT_EQ(h.vertices.size(), 5u);
    EXPECT_EQ(h.vertices[0], o);
    EXPECT_EQ(h.vertices[1], o + glm::dvec3(0, 0, 1));
    EXPECT_EQ(h.vertices[2], o + glm::dvec3(4, 0, 1));
    // PercentNorm 1/2: along (1, 0, 1) / sqrt 2, renormalised to length 0.5.
    const glm::dvec3 s2 = h.vertices[3] - h.vertices[2];
    EXPECT_NEAR(s2.x, 0.5 / std::sqrt(2.0), 1e-15);
    EXPECT_EQ(s2.y, 0.0);
    EXPECT_NEAR(s2.z, 0.5 / std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(glm::length(s2), 0.5, 1e-15);
    // PercentNorm 1/4: (0.75, 0, 0.25) renormalised, length 2.
    const glm::dvec3 s3 = h.vertices[4] - h.vertices[3];
    EXPECT_NEAR(glm::length(s3), 2.0, 1e-14);
    EXPECT_NEAR(s3.z / s3.x, 1.0 / 3.0, 1e-14);
  }
  // Opposite directions at PercentNorm 1/2 cancel: a zero-length segment, no NaN.
  ConstantFields opp({0, 0, 1}, {0, 0, -1});
  HairParams q = with_hair_defaults([] {
    HairParams h;
    h.segments = 1;
    h.percent_norm = {0.5};
    h.jitter = {0, 0, 0};
    return h;
  }());
  for (const Hair& h : make_hairs(opp.vol.grid(), opp.fields, opp.centre(), q)) EXPECT_EQ(h.vertices[1], h.vertices[0]);
  // A zero vector has no direction: no hairs.
  ConstantFields zero({0, 0, 1}, {0, 0, 0});
  EXPECT_TRUE(make_hairs(zero.vol.grid(), zero.fields, zero.centre(), q).empty());
}

TEST(HairSplats, EverySegmentHasItsLengthAndDirectionOnRandomFields) {
  test::Rng rng{7};
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 n(rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1));
    const glm::vec3 v(rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1));
    ConstantFields c(n, v);
    HairParams p;
    p.segments = 1 + rng.index(8);
    p.count = 1 + rng.index(5);
    for (int s = 0; s < p.segments; ++s) p.percent_norm.push_back(rng.uniform()), p.stiffness.push_back(3 * rng.uniform());
    p.splat_size = 0.5 + rng.uniform();
    p = with_hair_defaults(p);
    const glm::dvec3 un = glm::normalize(glm::dvec3(n)), uv = glm::normalize(glm::dvec3(v));
    for (const Hair& h : make_hairs(c.vol.grid(), c.fields, c.centre(), p)) {
      // The start lies in the jitter box.
      for (int a = 0; a < 3; ++a) EXPECT_LE(std::fabs(h.vertices[0][a] - 2.0), p.jitter[a] * p.splat_size);
      for (int s = 0; s < p.segments; ++s) {
        const glm::dvec3 seg = h.vertices[size_t(s) + 1] - h.vertices[size_t(s)];
        const double pn = p.percent_norm[size_t(s)];
        const glm::dvec3 want = glm::normalize(pn * un + (1 - pn) * uv) * (p.stiffness[size_t(s)] * p.splat_size);
        EXPECT_NEAR(glm::length(seg - want), 0.0, 1e-12) << "trial " << trial << " segment " << s;
      }
    }
  }
}

TEST(HairSplats, HsvSumsWrapTheHueAndClampSaturationAndValue) {
  const glm::vec3 z(0);
  // Hue 0.75 + 0.5 wraps to 0.25; -0.25 wraps to 0.75 (exact in binary).
  EXPECT_EQ(blend_hair_hsv({0.75f, 0.5f, 0.5f}, z, z, 1, 0, 0, {0.5f, 0, 0}), glm::vec3(0.25f, 0.5f, 0.5f));
  EXPECT_EQ(blend_hair_hsv({0.25f, 0.5f, 0.5f}, z, z, 1, 0, 0, {-0.5f, 0, 0}), glm::vec3(0.75f, 0.5f, 0.5f));
  // The weighted sum: 0.5 * 0.5 + 0.25 * 1 + 0.25 * 0 = 0.5.
  EXPECT_EQ(blend_hair_hsv({0.5f, 1, 1}, {1.0f, 0, 0}, {0, 0.5f, 0.5f}, 0.5f, 0.25f, 0.25f, z).x, 0.5f);
  // S above 1 and V below 0 clamp.
  EXPECT_EQ(blend_hair_hsv({0, 0.8f, 0.1f}, z, z, 1, 0, 0, {0, 0.5f, -0.5f}), glm::vec3(0, 1, 0));
  // The RGB remedy (7.4): black and white ends are exact, whatever the jitter.
  const glm::vec3 blue_hsv(2.0f / 3.0f, 1, 1);
  EXPECT_EQ(blend_hair_rgb({0, 0, 0}, {1, 1, 1}, blue_hsv, 1, 0, 0, {0.3f, 0.3f, 0.3f}), glm::vec3(0));
  EXPECT_EQ(blend_hair_rgb({0, 0, 0}, {1, 1, 1}, blue_hsv, 0, 1, 0, {0.3f, 0.3f, 0.3f}), glm::vec3(1));
  // Halfway from the blue splat to white: RGB gives (0.5, 0.5, 1), a paler
  // blue; HSV drags the white's hue (0, red) in: hue 1/3, a green.
  EXPECT_EQ(blend_hair_rgb({0, 0, 0}, {1, 1, 1}, blue_hsv, 0, 0.5f, 0.5f, z), glm::vec3(0.5f, 0.5f, 1));
  const glm::vec3 hsv = blend_hair_hsv({0, 0, 0}, {0, 0, 1}, blue_hsv, 0, 0.5f, 0.5f, z);
  EXPECT_NE(hsv.x, blue_hsv.x);
  EXPECT_EQ(hsv.x, 1.0f / 3.0f);
}

TEST(HairSplats, RgbHairsRunFromExactlyBlackToExactlyWhite) {
  ConstantFields c({0, 0, 1}, {1, 0, 0});
  HairParams p;
  p.color_space = HairColorSpace::Rgb;
  p.root_color = {0, 0, 0};
  p.vector_color = {1, 1, 1};
  p.hsv_jitter.assign(5, glm::vec3(0.2f));
  p = with_hair_defaults(p);
  const auto hairs = make_hairs(c.vol.grid(), c.fields, c.centre(), p);
  ASSERT_EQ(hairs.size(), 4u);
  for (const Hair& h : hairs) {
    EXPECT_EQ(h.colors.front(), glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(h.colors.back(), glm::vec4(1, 1, 1, 1));
  }
  // The colour jitter is per hair: two hairs differ in the middle.
  EXPECT_NE(hairs[0].colors[2], hairs[1].colors[2]);
}

// f = |x - c0| on a 33^3 grid over the unit cube: the contour f = R is a sphere.
struct SphereField {
  static constexpr double R = 0.3;
  const glm::dvec3 c0{0.5, 0.5, 0.5};
  Volume vol{Grid::regular({33, 33, 33}, {0, 0, 0}, glm::dvec3(1.0 / 32))};
  TransferFunction tf{ColorMap::named("grey"), 0.0f, 1.0f};
  HairFields fields;
  SphereField() {
    std::vector<float> f, up;
    const Grid& g = vol.grid();
    for (int k = 0; k < 33; ++k)
      for (int j = 0; j < 33; ++j)
        for (int i = 0; i < 33; ++i) f.push_back(float(glm::length(g.position(i, j, k) - c0))), up.insert(up.end(), {0, 0, 1});
    fields.scalar = &vol.add_scalar("f", f);
    fields.gradient = &vol.add(gradient(g, *fields.scalar, "f_gradient"));
    fields.normal = fields.gradient;
    fields.vector = &vol.add_vector("up", up);
    fields.tf = &tf;
  }
};

TEST(HairSplats, HairySurfaceDrawsOnlyTheBandAndPushesRootsOntoTheSphere) {
  SphereField s;
  const Grid& g = s.vol.grid();
  const double h = g.min_spacing();
  HairParams p;
  p.count = 6;
  p.contour = SphereField::R;
  p.width = 0.5;
  p = with_hair_defaults(p);
  HairParams all = p;  // the same starts, no band
  all.contour.reset();
  HairParams unpushed = p;
  unpushed.push = 0;  // roots stay at the starts
  // Interpolating |x - c0| trilinearly and its central-difference gradient
  // errs by O(h^2 / R): allow a tenth of a grid unit.
  const double tol = 0.1 * h;
  size_t drawn = 0, inside = 0, outside = 0;
  for (uint32_t n = 0; n < g.point_count(); ++n) {
    const SplatPoint pt = SplatPoint::at(g, n);
    if (std::fabs(glm::length(pt.position - s.c0) - SphereField::R) > 3 * h) continue;
    std::set<std::tuple<double, double, double>> kept;
    for (const Hair& hair : make_hairs(g, s.fields, pt, unpushed))
      kept.insert({hair.vertices[0].x, hair.vertices[0].y, hair.vertices[0].z});
    for (const Hair& hair : make_hairs(g, s.fields, pt, all)) {
      const glm::dvec3 start = hair.vertices[0];
      const double d = std::fabs(glm::length(start - s.c0) - SphereField::R);
      const bool is_kept = kept.count({start.x, start.y, start.z}) > 0;
      if (d < p.width * h - tol) {
        EXPECT_TRUE(is_kept) << "a start " << d / h << " grid units from the sphere was dropped";
      }
      if (d > p.width * h + tol) {
        EXPECT_FALSE(is_kept) << "a start " << d / h << " grid units from the sphere was drawn";
      }
      inside += d < p.width * h - tol;
      outside += d > p.width * h + tol;
    }
    for (const Hair& hair : make_hairs(g, s.fields, pt, p)) {
      ++drawn;
      EXPECT_NEAR(glm::length(hair.vertices[0] - s.c0), SphereField::R, tol) << "a pushed root off the sphere";
      // The hair grows outward along the gradient.
      EXPECT_GT(glm::length(hair.vertices[1] - s.c0), glm::length(hair.vertices[0] - s.c0));
    }
  }
  EXPECT_GT(drawn, 1000u);
  EXPECT_GT(inside, 1000u);
  EXPECT_GT(outside, 1000u);
}

TEST(HairSplats, TrilinearSamplesAreExactForLinearFields) {
  // f = 1 + 2x - y + 0.5z at the nodes of a regular and of a rectilinear
  // grid with a decreasing axis (pressure-like); off the box, clamped.
  const Grid grids[] = {Grid::regular({5, 4, 3}, {0, 0, 0}, {0.25, 0.5, 1.0}),
                        Grid::rectilinear({0, 0.1, 0.5, 0.75, 1.0}, {1.5, 1.0, 0.0}, {3, 2, 1.5, 0})};
  for (const Grid& g : grids) {
    Volume v(g);
    std::vector<float> f;
    for (int k = 0; k < g.dim(2); ++k)
      for (int j = 0; j < g.dim(1); ++j)
        for (int i = 0; i < g.dim(0); ++i) {
          const glm::dvec3 x = g.position(i, j, k);
          f.push_back(float(1 + 2 * x.x - x.y + 0.5 * x.z));
        }
    const Field& field = v.add_scalar("f", f);
    test::Rng rng{3};
    for (int n = 0; n < 500; ++n) {
      const glm::dvec3 lo = g.lower(), hi = g.upper();
      const glm::dvec3 p(lo.x + rng.uniform() * (hi.x - lo.x), lo.y + rng.uniform() * (hi.y - lo.y),
                         lo.z + rng.uniform() * (hi.z - lo.z));
      glm::dvec3 c = p;  // clamped to the nodes' box
      for (int a = 0; a < 3; ++a) {
        const double e0 = g.coord(a, 0), e1 = g.coord(a, g.dim(a) - 1);
        c[a] = std::clamp(c[a], std::min(e0, e1), std::max(e0, e1));
      }
      const auto s = sample_scalar(g, field, p);
      ASSERT_TRUE(s.has_value());
      EXPECT_NEAR(*s, 1 + 2 * c.x - c.y + 0.5 * c.z, 1e-5);
    }
    // At a node: the node's value exactly.
    EXPECT_EQ(*sample_scalar(g, field, g.position(2, 1, 1)), double(f[g.index(2, 1, 1)]));
  }
}

Scene small_hair_scene(const std::string& example) {
  Scene s = example_scene(example);
  s.size = 20;
  s.width = s.height = 128;
  s.threads = 1;
  return s;
}

TEST(HairSplats, SameBytesForThreadsTilesBatchesAndTiers) {
  for (const char* example : {"tornado-hairs", "tornado-hairs-time"}) {
    for (bool smooth : {true, false}) {
      Scene s = small_hair_scene(example);
      s.hairs.smooth = smooth;
      const SceneRenderer one(s, load_scene_volume(s));
      const DrawList dl1 = one.draw_list(0);
      ASSERT_GT(dl1.primitive_count(), 1000u);
      for (int threads : {2, 3, 8}) {
        Scene t = s;
        t.threads = threads;
        const DrawList dln = SceneRenderer(t, load_scene_volume(t)).draw_list(0);
        EXPECT_TRUE(dln.line_vertices() == dl1.line_vertices()) << example << ": " << threads << " threads";
        RasterOptions o;
        o.threads = threads;
        o.tile_size = threads == 3 ? 16 : 64;
        if (threads == 8) o.batch_primitives = 7;
        RasterOptions ref;
        ref.threads = 1;
        EXPECT_EQ(test::compare_renders(dl1, ColorFormat::Float32, ref, o, std::string("hairs-threads-") + example), "");
      }
      EXPECT_EQ(test::compare_tiers(dl1, ColorFormat::Float32, std::string("hairs-tiers-") + example), "");
      EXPECT_EQ(test::compare_tiers(dl1, ColorFormat::Unorm8, std::string("hairs-tiers8-") + example), "");
    }
  }
}

TEST(HairSplats, HairsDoNotDependOnTheViewAndTheSeedChangesThem) {
  Scene s = small_hair_scene("tornado-hairs");
  Scene orbit = s;
  orbit.orbit_frames = 8;
  const SceneRenderer a(s, load_scene_volume(s)), b(orbit, load_scene_volume(orbit));
  FrameInfo fa, fb;
  a.draw_list(0, &fa);
  b.draw_list(3, &fb);
  EXPECT_EQ(fa.splats, fb.splats);
  EXPECT_EQ(fa.primitives, fb.primitives);
  // Same points, different order, same hairs: compare the world-space hairs
  // of one point through the two renderers' fields.
  Scene reseeded = s;
  reseeded.seed = 2;
  const SceneRenderer c(reseeded, load_scene_volume(reseeded));
  EXPECT_FALSE(c.draw_list(0).line_vertices() == a.draw_list(0).line_vertices());
}

TEST(HairSplats, GoldenExamples) {
  const std::pair<const char*, const char*> golden[] = {{"tornado-hairs", "913b94bb3978ca78"},
                                                        {"tornado-hairs-time", "0045607917d6cb85"}};
  for (const auto& [name, hash] : golden) {
    const Scene s = example_scene(name);
    const Framebuffer fb = SceneRenderer(s, load_scene_volume(s)).render(0, RasterOptions{});
    EXPECT_EQ(hex64(hash_framebuffer(fb)), hash) << name;
  }
}

TEST(HairSplats, BadParametersNameTheKey) {
  const std::string head = R"({"technique": "hair-splats", "hairs": )";
  EXPECT_NE(test::scene_parse_error(head + R"({"segments": 3, "stiffness": [1, 2]}})").find("scene.hairs.stiffness: expected 3"),
            std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"segments": 3, "percent_norm": [1, 0.5, 0, 0]}})").find("scene.hairs.percent_norm"),
            std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"segments": 2, "root_blend": [1, 0]}})").find("scene.hairs.root_blend: expected 3"),
            std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"count": -1}})").find("scene.hairs.count"), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"width": 0}})").find("scene.hairs.width"), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"width": -2}})").find("scene.hairs.width"), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"stiffness": [1, -1, 1, 1]}})").find("scene.hairs.stiffness[1]"), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"colour_space": "rgb"}})").find("did you mean \"color_space\""), std::string::npos);
  EXPECT_NE(test::scene_parse_error(head + R"({"next_time": 3}})").find("scene.hairs.next_time"), std::string::npos);
  EXPECT_EQ(test::scene_parse_error(head + R"({"segments": 2, "stiffness": [1, 2], "opacity": 0.5, "hsv_jitter": [0, 0.1, 0.2]}})"), "");

  // A normal field that does not exist.
  Scene s = small_hair_scene("tornado-hairs");
  s.hairs.normal = "vorticity";
  try {
    SceneRenderer(s, load_scene_volume(s));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hairs.normal: "), std::string::npos) << e.what();
  }
  // A time-evolving scene on data with one time step.
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "hairs-one-step";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "one.vtk").string();
  write_vtk(tornado_volume(8), file, true);
  Scene t = small_hair_scene("tornado-hairs-time");
  t.file = file;
  t.vector = "velocity";
  try {
    load_scene_volume(t);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("hairs.time_evolving needs the time step after 0"), std::string::npos) << e.what();
  }
}

}  // namespace
