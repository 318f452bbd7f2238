// Cameras (window mapping, orbit, view-space vectors), colour maps,
// transfer functions and HSV helpers.
#include <gtest/gtest.h>

#include <cmath>

#include "volume/camera.h"
#include "volume/colormap.h"

using namespace refsplat;

namespace {

TEST(Camera, WindowMapping) {
  Camera ortho({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, Projection::Orthographic, 200, 100);
  ortho.set_ortho_height(2).set_clip_planes(1, 9);
  const WindowPoint c = ortho.to_window({0, 0, 0});
  EXPECT_DOUBLE_EQ(c.x, 100);
  EXPECT_DOUBLE_EQ(c.y, 50);
  EXPECT_DOUBLE_EQ(c.z, 0.5);
  EXPECT_EQ(c.q, 1.0);
  EXPECT_DOUBLE_EQ(ortho.to_window({1, 1, 0}).y, 100);  // half height = 1 world unit
  EXPECT_DOUBLE_EQ(ortho.to_window({2, 0, 0}).x, 200);  // aspect 2
  EXPECT_DOUBLE_EQ(ortho.to_window({0, 0, 4}).z, 0.0);  // the near plane
  Camera persp({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, Projection::Perspective, 100, 100);
  persp.set_fovy_degrees(90).set_clip_planes(1, 10);
  const WindowPoint p = persp.to_window({0, 5, 0});  // 45 degrees up at distance 5: the top edge
  EXPECT_NEAR(p.y, 100, 1e-9);
  EXPECT_NEAR(p.q, 1.0 / 5, 1e-12);
  EXPECT_NEAR(persp.to_window({0, 0, 4}).z, 0.0, 1e-12);
  EXPECT_NEAR(persp.to_window({0, 0, -5}).z, 1.0, 1e-12);
  EXPECT_FALSE(persp.to_window({0, 0, 6}).in_front);
}

TEST(Camera, OrbitAndViewVectors) {
  Camera cam({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, Projection::Perspective, 64, 64);
  const Camera quarter = cam.orbited(4, 16);
  EXPECT_NEAR(quarter.eye().x, 3, 1e-12);
  EXPECT_NEAR(quarter.eye().z, 0, 1e-12);
  EXPECT_EQ(cam.orbited(16, 16).eye(), cam.orbited(0, 16).eye());
  const glm::dvec3 v = cam.to_view_vector(cam.direction());
  EXPECT_NEAR(v.z, -1, 1e-12);  // the view direction points away from the viewer
  EXPECT_NEAR(cam.to_view_vector({1, 0, 0}).x, 1, 1e-12);
  EXPECT_THROW(Camera({0, 0, 0}, {0, 0, 0}, {0, 1, 0}, Projection::Orthographic, 4, 4), std::invalid_argument);
  EXPECT_THROW(Camera({0, 0, 1}, {0, 0, 0}, {0, 0, 1}, Projection::Orthographic, 4, 4), std::invalid_argument);
  EXPECT_THROW(Camera({0, 0, 1}, {0, 0, 0}, {0, 1, 0}, Projection::Orthographic, 0, 4), std::invalid_argument);
}

TEST(ColorMap, NamedMapsAndEnds) {
  EXPECT_EQ(ColorMap::named("grey").at(0.25f), glm::vec3(0.25f));
  const ColorMap c2h = ColorMap::named("cold-to-hot");
  EXPECT_EQ(c2h.at(0), glm::vec3(0, 0, 1));
  EXPECT_EQ(c2h.at(0.4f), glm::vec3(0, 1, 0));
  EXPECT_EQ(c2h.at(1), glm::vec3(1, 1, 1));
  EXPECT_EQ(ColorMap::named("hot-to-cold").at(0), glm::vec3(1, 1, 1));
  EXPECT_EQ(ColorMap::named("magenta-yellow").at(0.5f), glm::vec3(1, 0.5f, 0.5f));
  const glm::vec3 vlo = ColorMap::named("viridis").at(0), vhi = ColorMap::named("viridis").at(1);
  EXPECT_NEAR(vlo.r, 0x44 / 255.0f, 1e-6f);
  EXPECT_NEAR(vhi.g, 0xe7 / 255.0f, 1e-6f);
  // ParaView's Cool to Warm: blue end, red end, a light grey in the middle.
  const ColorMap cw = ColorMap::named("cool-to-warm");
  EXPECT_NEAR(cw.at(0).b, 0.752941f, 2e-3f);
  EXPECT_NEAR(cw.at(1).r, 0.705882f, 2e-3f);
  const glm::vec3 mid = cw.at(0.5f);
  EXPECT_NEAR(mid.r, 0.865f, 0.01f);
  EXPECT_NEAR(mid.g, 0.865f, 0.01f);
  EXPECT_NEAR(mid.b, 0.865f, 0.01f);
  EXPECT_EQ(c2h.at(std::nanf("")), c2h.at(0));
  try {
    ColorMap::named("jet");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("viridis"), std::string::npos);
  }
  EXPECT_THROW(ColorMap({{0.0f, {0, 0, 0}}}), std::invalid_argument);
  EXPECT_THROW(ColorMap({{0.0f, {0, 0, 0}}, {0.0f, {1, 1, 1}}, {1.0f, {1, 1, 1}}}), std::invalid_argument);
}

TEST(TransferFunction, ColourAndSeparateOpacityPoints) {
  const TransferFunction tf(ColorMap::named("grey"), 10, 20, {{12, 0.0f}, {14, 1.0f}, {18, 0.5f}});
  EXPECT_EQ(tf(15), glm::vec4(0.5f, 0.5f, 0.5f, 0.875f));
  EXPECT_EQ(tf(5).a, 0.0f);
  EXPECT_EQ(tf(25), glm::vec4(1, 1, 1, 0.5f));
  EXPECT_EQ(tf(13).a, 0.5f);
  EXPECT_THROW(TransferFunction(ColorMap::named("grey"), 2, 1), std::invalid_argument);
}

TEST(Hsv, RoundTripWrapAndClamp) {
  for (glm::vec3 c : {glm::vec3(1, 0, 0), glm::vec3(0.2f, 0.7f, 0.4f), glm::vec3(0.5f, 0.5f, 0.5f), glm::vec3(0.1f, 0.2f, 0.9f)}) {
    const glm::vec3 back = hsv_to_rgb(rgb_to_hsv(c));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], c[k], 1e-6f);
  }
  EXPECT_NEAR(rgb_to_hsv({0, 1, 0}).x, 1.0f / 3, 1e-6f);
  const glm::vec3 j = jitter_hsv({0.9f, 0.95f, 0.1f}, {0.3f, 0.2f, -0.3f});
  EXPECT_NEAR(j.x, 0.2f, 1e-6f);  // the hue wraps
  EXPECT_EQ(j.y, 1.0f);           // S and V clamp
  EXPECT_EQ(j.z, 0.0f);
}

}  // namespace
