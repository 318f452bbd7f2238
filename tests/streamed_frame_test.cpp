// Streamed frames (Scene::drawlist_chunk_bytes): a frame drawn in chunks of
// DrawList, each generated and rasterized before the next, has the bytes of
// the whole DrawList rasterized at once, for every technique, chunk budget,
// thread count and framebuffer format; and the chunks stay near the budget.
#include <gtest/gtest.h>

#include "io/image_hash.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"

using namespace refsplat;

namespace {

Scene small(const char* example) {
  Scene s = example_scene(example);
  s.size = 16;
  s.width = s.height = 64;
  return s;
}

// The whole DrawList, rasterized at once: the image a frame must have.
std::string whole_frame_hash(const SceneRenderer& sr, int frame) {
  const DrawList dl = sr.draw_list(frame);
  Framebuffer fb(dl.width(), dl.height(), sr.scene().framebuffer);
  RasterOptions one_thread;
  one_thread.threads = 1;
  rasterize(dl, fb, one_thread);
  return hex64(hash_framebuffer(fb));
}

}  // namespace

TEST(StreamedFrame, ChunksDrawTheWholeDrawListsBytes) {
  struct Case {
    const char* example;
    void (*change)(Scene&);
    const char* what;
  };
  const Case cases[] = {
      {"tornado", [](Scene&) {}, "texture splats over a plane"},
      {"tornado", [](Scene& s) { s.order = DrawOrder::DepthSorted; s.projection = Projection::Perspective; }, "depth order, perspective"},
      {"tornado", [](Scene& s) { s.framebuffer = ColorFormat::Unorm8; s.kind = SplatKind::GaussianMesh; }, "Gaussian meshes, 8-bit"},
      {"tornado-vands", [](Scene&) {}, "VandS"},
      {"tornado-line-bundles", [](Scene& s) { s.orbit_frames = 7; }, "line bundles, orbited"},
      {"tornado-noise", [](Scene&) {}, "noise splats"},
      {"tornado-hairs", [](Scene&) {}, "a hairy surface"},
      {"tornado-hairs-time", [](Scene&) {}, "time-evolving hairs"},
  };
  for (const Case& c : cases) {
    Scene s = small(c.example);
    c.change(s);
    const int frame = s.orbit_frames > 0 ? 3 : 0;
    s.drawlist_chunk_bytes = 0;
    const std::string want = whole_frame_hash(SceneRenderer(s, load_scene_volume(s)), frame);
    // 1 byte: a point a chunk; then chunks of a few and of many points.
    const std::pair<size_t, int> budget_threads[] = {{0, 3}, {1, 1}, {6000, 3}, {100000, 1}, {100000, 3}};
    for (const auto& [budget, threads] : budget_threads) {
      s.drawlist_chunk_bytes = budget;
      s.threads = threads;
      const SceneRenderer sr(s, load_scene_volume(s));
      FrameInfo fi;
      const Framebuffer fb = sr.render(frame, RasterOptions{}, &fi);
      EXPECT_EQ(hex64(hash_framebuffer(fb)), want) << c.example << " (" << c.what << "), budget " << budget
                                                   << " bytes, " << threads << " threads, " << fi.chunks << " chunks";
      if (budget == 1) {
        EXPECT_EQ(fi.chunks, fi.selected) << c.example << " (" << c.what << ")";
      }
      if (budget == 0) {
        EXPECT_EQ(fi.chunks, fi.selected > 0 ? 1u : 0u) << c.example << " (" << c.what << ")";
      }
    }
  }
}

// The chunks are bounded by the budget, not by the splat count: a frame's
// largest chunk stays within twice its budget (the first chunk's size is a
// guess; a chunk's tables round up) while the whole DrawList is far larger.
TEST(StreamedFrame, ChunksStayNearTheBudget) {
  for (const char* example : {"tornado", "tornado-line-bundles", "tornado-vands"}) {
    Scene s = example_scene(example);
    s.size = 40;
    s.width = s.height = 128;
    s.drawlist_chunk_bytes = 0;
    const size_t whole = SceneRenderer(s, load_scene_volume(s)).draw_list(0).table_bytes();
    s.drawlist_chunk_bytes = whole / 16;
    FrameInfo fi;
    SceneRenderer(s, load_scene_volume(s)).render(0, RasterOptions{}, &fi);
    EXPECT_GE(fi.chunks, 8u) << example;
    EXPECT_LE(fi.largest_chunk_bytes, 2 * s.drawlist_chunk_bytes) << example << ": whole DrawList " << whole << " bytes";
  }
}

// render() counts what a whole DrawList counts.
TEST(StreamedFrame, CountsAreTheWholeFramesCounts) {
  Scene s = small("tornado-line-bundles");
  s.drawlist_chunk_bytes = 0;
  const SceneRenderer whole(s, load_scene_volume(s));
  FrameInfo want;
  const DrawList dl = whole.draw_list(0, &want);
  s.drawlist_chunk_bytes = 5000;
  FrameInfo got;
  SceneRenderer(s, load_scene_volume(s)).render(0, RasterOptions{}, &got);
  EXPECT_GT(got.chunks, 1u);
  EXPECT_EQ(got.splats, want.splats);
  EXPECT_EQ(got.selected, want.selected);
  EXPECT_EQ(got.points, want.points);
  EXPECT_EQ(got.primitives, dl.primitive_count());
}
