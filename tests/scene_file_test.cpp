// Scene files: defaults, a full scene, and a table of bad scenes with the
// message each must produce.
#include <gtest/gtest.h>

#include "io/scene_file.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"

#include "scene_test_util.h"

using namespace refsplat;

namespace {

TEST(SceneFile, DefaultsAndAFullScene) {
  const Scene d = parse_scene("{}");
  EXPECT_EQ(d.procedural, "tornado");
  EXPECT_EQ(d.scalar, "magnitude");
  EXPECT_EQ(d.kind, SplatKind::Texture);
  EXPECT_EQ(d.width, 512);
  const Scene s = parse_scene(R"({
    "refsplat_scene": 1,
    "data": {"procedural": "gravity", "size": 20},
    "scalar": "potential",
    "transfer_function": {"colormap": "viridis", "range": [-10, 0], "opacity": [[-10, 0.5], [0, 0.0]], "opacity_scale": 0.5},
    "selection": {"range": [-5, 0], "stride": 2},
    "splat": {"kind": "gaussian-mesh", "kernel": "gaussian", "size": 1.5, "texture_size": 64, "texture_type": "float", "extent": 2.1},
    "optical_model": "emission", "order": "depth",
    "camera": {"projection": "perspective", "eye": [3, 2, 1], "target": [0.5, 0.5, 0.5], "up": [0, 0, 1], "fovy": 40, "orbit_frames": 16},
    "image": {"width": 320, "height": 200, "background": [1, 1, 1, 1], "framebuffer": "unorm8"},
    "opaque": {"planes": [{"center": [0.5, 0.5, 0], "normal": [0, 0, 1], "size": 2, "color": [0.5, 0.5, 0.5]}],
               "isosurface": {"field": "potential", "value": -3, "color": [1, 0, 0]}},
    "seed": 7, "threads": 2, "drawlist_chunk_mb": 48})");
  EXPECT_EQ(s.drawlist_chunk_bytes, size_t(48) << 20);
  EXPECT_EQ(parse_scene("{}").drawlist_chunk_bytes, size_t(64) << 20);
  EXPECT_EQ(s.procedural, "gravity");
  EXPECT_EQ(s.kind, SplatKind::GaussianMesh);
  EXPECT_EQ(s.kernel, KernelKind::Gaussian);
  EXPECT_EQ(s.model, OpticalModel::Emission);
  EXPECT_EQ(s.order, DrawOrder::DepthSorted);
  EXPECT_EQ(s.orbit_frames, 16);
  EXPECT_EQ(s.framebuffer, ColorFormat::Unorm8);
  EXPECT_EQ(s.texture_type, TexelType::F32);
  ASSERT_TRUE(s.isosurface);
  EXPECT_EQ(s.isosurface->value, -3.0f);
  EXPECT_EQ(s.planes.size(), 1u);
  // It renders, and the orbit's frame 16 is frame 0.
  Scene small = s;
  small.width = small.height = 48;
  const SceneRenderer r(small, load_scene_volume(small));
  EXPECT_EQ(r.camera(16).eye(), r.camera(0).eye());
  EXPECT_GT(r.draw_list(0).primitive_count(), 100u);
}

TEST(SceneFile, BadScenesAreRejectedWithThePathAndAHint) {
  const std::pair<const char*, const char*> cases[] = {
      {"{", "not valid JSON"},
      {"[]", "scene: expected an object, got an array"},
      {R"({"splat": {"kidn": "texture"}})", "scene.splat.kidn: unknown key (did you mean \"kind\"?)"},
      {R"({"imgae": {}})", "scene.imgae: unknown key (did you mean \"image\"?)"},
      {R"({"splat": {"kind": "textre"}})", "scene.splat.kind: expected one of constant, polygon, gaussian-mesh, texture; got \"textre\" (did you mean \"texture\"?)"},
      {R"({"image": {"width": "512"}})", "scene.image.width: expected an integer, got a string"},
      {R"({"image": {"width": 0}})", "scene.image.width: must be in 1..16384, got 0"},
      {R"({"image": {"height": -5}})", "scene.image.height: must be in 1..16384, got -5"},
      {R"({"image": {"width": 1.5}})", "scene.image.width: expected an integer, got a number"},
      {R"({"splat": {"size": -1}})", "scene.splat.size: must be in (0, 10], got -1"},
      {R"({"splat": {"size": 0}})", "scene.splat.size: must be in (0, 10], got 0"},
      {R"({"data": {"size": 1}})", "scene.data.size: must be in 2..1024, got 1"},
      {R"({"data": {"procedural": "hurricane"}})", "scene.data.procedural: expected one of tornado, gravity, sines; got \"hurricane\""},
      {R"({"camera": {"eye": [1, 2]}})", "scene.camera.eye: expected an array of 3 numbers"},
      {R"({"camera": {"eye": [1, "x", 2]}})", "scene.camera.eye[1]: expected a number, got a string"},
      {R"({"camera": {"fovy": 200}})", "scene.camera.fovy: must be in (0, 179], got 200"},
      {R"({"image": {"background": [0, 0, 2, 1]}})", "scene.image.background[2]: must be in [0, 1], got 2"},
      {R"({"transfer_function": {"colormap": "jet"}})", "scene.transfer_function.colormap: expected one of grey, cold-to-hot"},
      {R"({"transfer_function": {"range": [1, 0]}})", "scene.transfer_function.range: needs lo <= hi"},
      {R"({"transfer_function": {"opacity": [[0, 0.5], [0, 1]]}})", "scene.transfer_function.opacity[1][0]: opacity points must be in increasing value order"},
      {R"({"transfer_function": {"opacity": [[0, 1.5]]}})", "scene.transfer_function.opacity[0][1]: alpha must be in [0, 1], got 1.5"},
      {R"({"selection": {"stride": 0}})", "scene.selection.stride: must be in 1..1024, got 0"},
      {R"({"opaque": {"planes": [{"normal": [0, 0, 0]}]}})", "scene.opaque.planes[0].normal: must not be zero"},
      {R"({"opaque": {"isosurface": {"field": "magnitude"}}})", "scene.opaque.isosurface.value: missing"},
      {R"({"threads": -1})", "scene.threads: must be in 0..1024, got -1"},
      {R"({"data": {"vertical": "pressure"}})", "scene.data.vertical: expected one of coordinate, index, log; got \"pressure\""},
      {R"({"data": {"z_scale": 0}})", "scene.data.z_scale: must be in (0, 1000000], got 0"},
      {R"({"refsplat_scene": 2})", "scene.refsplat_scene: must be in 1..1, got 2"},
      {"{\"data\":\n {\"size\": 1e400}}", "scene: not valid JSON: number overflow parsing '1e400' at line 2, column 11"},
  };
  for (const auto& [text, want] : cases) {
    const std::string got = test::scene_parse_error(text);
    EXPECT_NE(got.find(want), std::string::npos) << "scene " << text << "\n  wanted: " << want << "\n  got:    " << got;
  }
}

TEST(SceneFile, UnknownFieldsFailWhenTheSceneIsPrepared) {
  Scene s = parse_scene(R"({"scalar": "vorticity", "data": {"size": 8}})");
  try {
    SceneRenderer r(s, load_scene_volume(s));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no field 'vorticity' (the volume has: velocity, magnitude, height)"), std::string::npos);
  }
}

}  // namespace
