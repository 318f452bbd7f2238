// Scalar splatting end to end: flatness of a splatted constant layer, the
// emission integral through a thick slab, thread-count independence for
// every splat kind and optical model, isosurfaces, golden hashes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "scene/names.h"
#include "io/image_hash.h"
#include "splat/footprint_texture.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"
#include "splat/splat_common.h"
#include "splat/techniques.h"
#include "test_util.h"
#include "volume/vertical.h"

using namespace refsplat;

namespace {

struct Ripple {
  float lo, hi;
};

// One 40 x 40 layer of unit density seen straight on, 8 pixels per grid
// unit, emission only: every interior pixel is the lattice sum of footprints.
Ripple constant_layer(KernelKind kind, int tex_size, TexelType type, SplatKind splat = SplatKind::Texture) {
  Volume v(Grid::regular({40, 40, 1}));
  const Field& f = v.add_scalar("one", std::vector<float>(1600, 1.0f));
  const Kernel k(kind);
  Camera cam({19.5, 19.5, 10}, {19.5, 19.5, 0}, {0, 1, 0}, Projection::Orthographic, 320, 320);
  cam.set_ortho_height(40).set_clip_planes(1, 20);
  DrawList dl(320, 320);
  dl.clear({{0, 0, 0, 0}, 1, true, true});
  ScalarSplatParams cfg;
  cfg.kind = splat;
  cfg.model = OpticalModel::Emission;
  cfg.kernel = &k;
  cfg.texture_extent = k.support();
  FootprintTextureParams spec;
  spec.resolution = tex_size;
  spec.extent = k.support();
  spec.type = type;
  if (splat == SplatKind::Texture) cfg.texture = dl.upload_texture(footprint_texture(k, spec));
  std::vector<uint32_t> order(1600);
  for (uint32_t i = 0; i < 1600; ++i) order[i] = i;
  const TransferFunction tf(ColorMap::named("grey"), 0, 1);
  emit_scalar_splats(dl, SplatPoints(v.grid(), order), f, cam, tf, cfg);
  const Framebuffer fb = test::render(dl);
  Ripple r{1e9f, -1e9f};
  for (int y = 80; y < 240; ++y)
    for (int x = 80; x < 240; ++x) {
      const float val = fb.color(x, y)[0];
      r.lo = std::min(r.lo, val);
      r.hi = std::max(r.hi, val);
    }
  return r;
}

// The generators take their splats' bases from splat_bases(), a block of
// points at a time: each must be splat_basis()'s, bit for bit, whatever the
// block's first point.
TEST(SplatBases, AreSplatBasisOfEachPointOfTheBlock) {
  const Grid grid = Grid::regular({8, 8, 8});
  std::vector<uint32_t> order(512);
  for (uint32_t i = 0; i < 512; ++i) order[i] = (i * 37u) % 512u;  // not the grid's order
  const SplatPoints points(grid, order);
  for (const Projection proj : {Projection::Perspective, Projection::Orthographic}) {
    const Camera cam({-6.5, 21.0, 13.25}, {3.5, 3.5, 3.5}, {0, 0, 1}, proj, 256, 192);
    std::vector<SplatBasis> out(3);  // resized by the call
    splat_bases(cam, points, 37, 300, out);
    ASSERT_EQ(out.size(), 263u);
    for (size_t n = 37; n < 300; ++n) {
      glm::dvec3 u, v;
      splat_basis(cam, points[n].position, u, v);
      EXPECT_EQ(out[n - 37].point.index, points[n].index) << n;
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(out[n - 37].point.position[k], points[n].position[k]) << n;
        EXPECT_EQ(out[n - 37].u[k], u[k]) << n;
        EXPECT_EQ(out[n - 37].v[k], v[k]) << n;
      }
    }
  }
}

TEST(Splat, ConstantLayerIsFlatWithinTheLatticeRipple) {
  const Ripple fine = constant_layer(KernelKind::CrawfisMax, 256, TexelType::F32);
  std::printf("[ constant layer, Crawfis-Max float 256^2 texture: [%.5f, %.5f] ]\n", fine.lo, fine.hi);
  EXPECT_GT(fine.lo, 0.9980f);
  EXPECT_LT(fine.hi, 1.0030f);
  for (int res : {16, 32, 64}) {
    const Ripple f = constant_layer(KernelKind::CrawfisMax, res, TexelType::F32);
    const Ripple b = constant_layer(KernelKind::CrawfisMax, res, TexelType::U8);
    std::printf("[ Crawfis-Max %dx%d texture: float [%.5f, %.5f], 8-bit [%.5f, %.5f] ]\n", res, res, f.lo, f.hi, b.lo, b.hi);
    EXPECT_GT(b.hi - b.lo, fine.hi - fine.lo);  // 8-bit texels ripple more
  }
  const Ripple g = constant_layer(KernelKind::Gaussian, 256, TexelType::F32);
  std::printf("[ truncated Gaussian, same support, float 256^2: [%.5f, %.5f] ]\n", g.lo, g.hi);
  EXPECT_GT(g.hi - g.lo, 3 * (fine.hi - fine.lo));
}

TEST(Splat, ThickSlabUnderEmissionIntegratesThePathLength) {
  const int n = 24;
  Volume v(Grid::regular({n, n, n}));
  const Field& f = v.add_scalar("one", std::vector<float>(size_t(n) * n * n, 1.0f));
  const Kernel k(KernelKind::CrawfisMax);
  const glm::dvec3 centre(11.5, 11.5, 11.5), dir = glm::normalize(glm::dvec3(0.3, 0.2, 1.0));
  Camera cam(centre + 40.0 * dir, centre, {0, 1, 0}, Projection::Orthographic, 64, 64);
  cam.set_ortho_height(64).set_clip_planes(1, 80);
  DrawList dl(64, 64);
  dl.clear({{0, 0, 0, 0}, 1, true, true});
  ScalarSplatParams cfg;
  cfg.kind = SplatKind::Texture;
  cfg.model = OpticalModel::Emission;
  cfg.kernel = &k;
  cfg.texture_extent = k.support();
  FootprintTextureParams spec;
  spec.resolution = 256;
  spec.type = TexelType::F32;
  cfg.texture = dl.upload_texture(footprint_texture(k, spec));
  Octree o(v.grid());
  const auto order = back_to_front(o, cam, Selection{});
  emit_scalar_splats(dl, SplatPoints(v.grid(), order), f, cam, TransferFunction(ColorMap::named("grey"), 0, 1), cfg);
  const Framebuffer fb = test::render(dl);
  // The central ray enters and leaves through the z faces of the cells'
  // box [-0.5, 23.5]^3: path length 24 / cos(theta).
  const double expected = 24.0 / dir.z;
  double worst = 0;
  for (int y = 30; y < 34; ++y)
    for (int x = 30; x < 34; ++x) worst = std::max(worst, std::fabs(fb.color(x, y)[0] / expected - 1));
  std::printf("[ slab: centre %.4f, path length %.4f, worst relative error %.2e ]\n", fb.color(32, 32)[0], expected, worst);
  EXPECT_LT(worst, 0.005);
}

Scene small_scene(SplatKind kind, OpticalModel model, Projection proj) {
  Scene s;
  s.size = 20;
  s.kind = kind;
  s.model = model;
  s.projection = proj;
  s.width = s.height = 96;
  s.opacity = {{0.0f, 0.0f}, {0.3f, 0.5f}};
  s.eye = glm::dvec3(2.5, 1.8, 2.2);
  s.up = {0, 0, 1};
  s.threads = 1;
  if (model == OpticalModel::Absorption) s.background = {1, 1, 1, 1};
  return s;
}

TEST(Splat, EveryKindAndModelIsThreadCountIndependent) {
  for (SplatKind kind : {SplatKind::Constant, SplatKind::Polygon, SplatKind::GaussianMesh, SplatKind::Texture})
    for (OpticalModel model : {OpticalModel::Over, OpticalModel::Emission, OpticalModel::Absorption})
      for (Projection proj : {Projection::Orthographic, Projection::Perspective}) {
        Scene s = small_scene(kind, model, proj);
        const Framebuffer a = SceneRenderer(s, load_scene_volume(s)).render(0, RasterOptions{});
        s.threads = 2;
        RasterOptions two;
        two.threads = 2;
        two.tile_size = 16;
        const Framebuffer b = SceneRenderer(s, load_scene_volume(s)).render(0, two);
        EXPECT_TRUE(test::same_pixels(a, b)) << to_string(kind) << " " << to_string(model);
        // Something was drawn.
        float lo = 1e9f, hi = -1e9f;
        for (int y = 0; y < 96; ++y)
          for (int x = 0; x < 96; ++x) lo = std::min(lo, a.color(x, y)[1]), hi = std::max(hi, a.color(x, y)[1]);
        EXPECT_GT(hi - lo, 0.05f) << to_string(kind) << " " << to_string(model);
      }
}

TEST(Splat, OpaqueGeometryHidesSplatsBehindIt) {
  // A plane through the middle of the volume, facing the eye: the half of
  // the tornado behind it is hidden, so the image changes when it is removed
  // only in front... compare with and without splats behind.
  Scene s = small_scene(SplatKind::Texture, OpticalModel::Emission, Projection::Orthographic);
  s.eye = glm::dvec3(0.5, 0.5, 3);
  s.up = {0, 1, 0};
  PlaneParams p;
  p.center = {0.5, 0.5, 1.2};  // in front of the whole volume: hides everything
  p.normal = {0, 0, 1};
  p.size = 4;
  p.color = {0.2f, 0.4f, 0.6f};
  s.planes.push_back(p);
  const Framebuffer fb = SceneRenderer(s, load_scene_volume(s)).render(0, RasterOptions{});
  const Rgba c = fb.color(48, 48);
  EXPECT_NEAR(c[2], 0.6f, 1e-6f);  // the lit plane, facing the light: full colour
  EXPECT_NEAR(c[0], 0.2f, 1e-6f);
}

TEST(Isosurface, SphereAreaAndWatertightness) {
  const int n = 41;
  Volume v(Grid::regular({n, n, n}, {-1, -1, -1}, glm::dvec3(2.0 / (n - 1))));
  std::vector<float> r(size_t(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) r[v.grid().index(i, j, k)] = float(glm::length(v.grid().position(i, j, k)));
  const Field& f = v.add_scalar("r", r);
  const TriangleMesh m = isosurface(v.grid(), f, 0.7f);
  double area = 0;
  for (size_t t = 0; t < m.positions.size(); t += 3)
    area += 0.5 * glm::length(glm::cross(glm::dvec3(m.positions[t + 1] - m.positions[t]),
                                         glm::dvec3(m.positions[t + 2] - m.positions[t])));
  EXPECT_NEAR(area / (4 * M_PI * 0.49), 1.0, 0.02);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.positions[i]), 0.7, 0.02);
    EXPECT_GT(glm::dot(m.normals[i], -glm::normalize(m.positions[i])), 0.95f);  // towards lower values: inwards
  }
}

TEST(Splat, GoldenHashes) {
  struct Case {
    SplatKind kind;
    Projection proj;
    const char* hash;
  };
  const Case cases[] = {
      {SplatKind::Texture, Projection::Orthographic, "806d3194e04f3539"},
      {SplatKind::Texture, Projection::Perspective, "d323e187979a6ae5"},
      {SplatKind::Constant, Projection::Orthographic, "7cdc7a350b11382f"},
      {SplatKind::Constant, Projection::Perspective, "8e38fc8009fca942"},
      {SplatKind::Polygon, Projection::Orthographic, "11a18a7e096973c8"},
      {SplatKind::Polygon, Projection::Perspective, "b4adb0cf6df4696f"},
      {SplatKind::GaussianMesh, Projection::Orthographic, "253c8b7ed97ee07f"},
      {SplatKind::GaussianMesh, Projection::Perspective, "10b30e710de706df"},
  };
  for (const Case& c : cases) {
    Scene s = small_scene(c.kind, OpticalModel::Over, c.proj);
    s.size = 32;
    s.width = s.height = 128;
    const Framebuffer fb = SceneRenderer(s, load_scene_volume(s)).render(0, RasterOptions{});
    EXPECT_EQ(hex64(hash_framebuffer(fb)), c.hash) << to_string(c.kind) << (c.proj == Projection::Orthographic ? " ortho" : " persp");
  }
}

// Seams (issue: faint lines every 8 grid points in the default view): a
// smooth ramp viewed along each axis in the octree order shows no jump at
// subtree edges beyond the interior's variation, and equals the depth order.
double worst_second_difference(const Framebuffer& fb, int axis_row) {
  // Luminance along the middle row (or column), interior only.
  const int n = axis_row == 0 ? fb.width() : fb.height();
  std::vector<double> l(static_cast<size_t>(n));
  for (int q = 0; q < n; ++q) {
    const Rgba c = axis_row == 0 ? fb.color(q, fb.height() / 2) : fb.color(fb.width() / 2, q);
    l[size_t(q)] = double(c[0]) + c[1] + c[2];
  }
  // Second differences one lattice period (4 pixels) apart: the footprint
  // ripple repeats with the period and cancels; the ramp is nearly linear.
  double worst = 0;
  // The volume covers about the middle 55 % of the image (framing fits its
  // bounding sphere): stay well inside it, away from its edges.
  for (int q = n / 2 - n / 5; q <= n / 2 + n / 5; ++q)
    worst = std::max(worst, std::fabs(l[size_t(q - 4)] - 2 * l[size_t(q)] + l[size_t(q + 4)]));
  return worst;
}

TEST(Splat, AxisAlignedViewsHaveNoSeamsAtSubtreeEdges) {
  const int n = 33;
  Volume v(Grid::regular({n, n, n}, {0, 0, 0}, {1.0 / (n - 1), 1.0 / (n - 1), 1.0 / (n - 1)}));
  std::vector<float> ramp(size_t(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) ramp[v.grid().index(i, j, k)] = float(i + j + k) / float(3 * (n - 1));
  v.add_scalar("ramp", ramp);
  const glm::dvec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::dvec3& axis : axes) {
    Scene s;
    s.scalar = "ramp";
    s.colormap = "grey";  // linear: the ramp stays a ramp on screen
    s.opacity = {{0.0f, 0.05f}, {1.0f, 0.05f}};
    s.width = s.height = 132;  // four pixels a grid point
    s.eye = glm::dvec3(0.5) + 3.0 * axis;
    s.up = axis.y == 0 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    s.order = DrawOrder::Octree;
    const Framebuffer octree = SceneRenderer(s, drawn_volume(v, s.vertical, s.z_scale)).render(0, RasterOptions{});
    s.order = DrawOrder::DepthSorted;
    const Framebuffer sorted = SceneRenderer(s, drawn_volume(v, s.vertical, s.z_scale)).render(0, RasterOptions{});
    SCOPED_TRACE("view along " + std::to_string(axis.x) + " " + std::to_string(axis.y) + " " + std::to_string(axis.z));
    for (int dir : {0, 1}) {
      // The ramp's own curvature on screen is nil; the footprint ripple is
      // what the depth order shows. A seam is a spike well above it.
      const double seam = worst_second_difference(octree, dir), ripple = worst_second_difference(sorted, dir);
      EXPECT_LE(seam, 1.5 * ripple + 1e-4) << (dir == 0 ? "along rows" : "along columns");
    }
    EXPECT_TRUE(test::same_pixels(octree, sorted)) << test::first_difference(octree, sorted);
  }
}

// A stretched z axis carries the scene's eye and target along (they are in
// the data's coordinates), so the view still frames the volume.
TEST(Splat, ZScaleKeepsTheCameraOnTheVolume) {
  Scene s = example_scene("tornado");
  s.size = 16;
  s.width = s.height = 96;
  s.planes.clear();
  for (double z_scale : {1.0, 10.0, 0.1}) {
    s.z_scale = z_scale;
    const SceneRenderer r(s, load_scene_volume(s));
    EXPECT_NEAR(r.drawn_point(*s.eye).z, s.eye->z * z_scale, 1e-6 * z_scale);
    FrameInfo fi;
    r.render(0, RasterOptions{}, &fi);
    EXPECT_LT(double(fi.culled), 0.05 * double(fi.primitives)) << "z_scale " << z_scale;
  }
}

// Derived fields of any vector or scalar, by the names refsplat info lists.
TEST(Splat, DerivedFieldsByName) {
  Scene s;
  s.size = 10;
  s.width = s.height = 48;
  for (const char* name : {"velocity_magnitude", "velocity_x", "velocity_z", "magnitude_gradient_magnitude"}) {
    s.scalar = name;
    const SceneRenderer r(s, load_scene_volume(s));
    EXPECT_TRUE(r.volume().has(name)) << name;
    EXPECT_GT(r.draw_list(0).primitive_count(), 0u) << name;
  }
  // The derived magnitude is the procedural one, to float rounding.
  s.scalar = "velocity_magnitude";
  const SceneRenderer r(s, load_scene_volume(s));
  const auto& derived = r.volume().field("velocity_magnitude").data;
  const auto& analytic = r.volume().field("magnitude").data;  // from the double velocity
  ASSERT_EQ(derived.size(), analytic.size());
  for (size_t p = 0; p < derived.size(); ++p) EXPECT_NEAR(derived[p], analytic[p], 1e-6f * (1 + analytic[p]));
  // Line bundles along a derived vector.
  s.technique = Technique::LineBundles;
  s.scalar = "magnitude";
  s.vector = "magnitude_gradient";
  EXPECT_GT(SceneRenderer(s, load_scene_volume(s)).draw_list(0).primitive_count(), 0u);
  // A vector named as the scalar says what to use instead.
  s.technique = Technique::Scalar;
  s.scalar = "velocity";
  try {
    SceneRenderer(s, load_scene_volume(s));
    ADD_FAILURE() << "a vector was taken as the scalar";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("use velocity_magnitude, or a component: velocity_x"), std::string::npos)
        << e.what();
  }
  s.scalar = "speed";
  try {
    SceneRenderer(s, load_scene_volume(s));
    ADD_FAILURE() << "an unknown field was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("velocity_magnitude"), std::string::npos) << e.what();
  }
}

// camera.zoom magnifies both projections about the image centre.
TEST(Splat, CameraZoomMagnifies) {
  for (Projection proj : {Projection::Orthographic, Projection::Perspective}) {
    Scene s;
    s.size = 8;
    s.projection = proj;
    s.width = 200;
    s.height = 100;
    const SceneRenderer one(s, load_scene_volume(s));
    s.zoom = 2;
    const SceneRenderer two(s, load_scene_volume(s));
    const glm::dvec3 p(0.8, 0.3, 0.5);  // on the target's plane: x, y as the image sees them
    const WindowPoint a = one.camera(0).to_window(p), b = two.camera(0).to_window(p);
    EXPECT_NEAR(b.x - 100, 2 * (a.x - 100), 1e-9) << (proj == Projection::Orthographic ? "ortho" : "persp");
    EXPECT_NEAR(b.y - 50, 2 * (a.y - 50), 1e-9) << (proj == Projection::Orthographic ? "ortho" : "persp");
  }
}

// The default opacity shows the inside of the volume: a change at its
// centre changes the image (with a constant 1 the front layer hid it).
TEST(Splat, DefaultOpacityShowsTheInside) {
  auto centre_pixel = [](float centre_value, std::vector<std::pair<float, float>> opacity) {
    const int n = 17;
    Volume v(Grid::regular({n, n, n}, {0, 0, 0}, glm::dvec3(1.0 / (n - 1))));
    std::vector<float> f(size_t(n) * n * n, 0.5f);
    f[v.grid().index(n / 2, n / 2, n / 2)] = centre_value;
    f[0] = 0, f[1] = 1;  // the same range in both
    v.add_scalar("f", f);
    Scene s;
    s.scalar = "f";
    s.opacity = std::move(opacity);
    s.width = s.height = 64;
    const Framebuffer fb = SceneRenderer(s, drawn_volume(v, s.vertical, s.z_scale)).render(0, RasterOptions{});
    return fb.color(32, 32);
  };
  auto difference = [&](std::vector<std::pair<float, float>> opacity) {
    const Rgba a = centre_pixel(0.9f, opacity), b = centre_pixel(0.1f, opacity);
    return std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]);
  };
  const float ramp = difference({}), opaque = difference({{0.0f, 1.0f}});
  std::printf("[ centre change seen: default %.4g, constant 1 %.4g ]\n", ramp, opaque);
  EXPECT_GT(ramp, 0.02f);
  EXPECT_GT(ramp, 1000 * opaque);  // constant 1: hidden behind the front layers
}

}  // namespace
